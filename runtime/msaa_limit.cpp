#include "msaa_limit.h"

#include <epoxy/gl.h>

#include "inkfin/failure.h"
#include "options.h"

namespace inkfin {

void require_msaa_supported(int samples) {
    if (samples <= 1) return;
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    const std::string problem = msaa_problem(samples, max_samples);
    if (!problem.empty()) throw Failure(kExitUsage, "--msaa", problem);
}

}  // namespace inkfin
