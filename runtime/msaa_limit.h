// msaa_limit.h — --msaa against what the current GL can do, asked right after the context is
// made, so a request beyond it is a usage error before any upload or drawing.
#pragma once

namespace inkfin {

// Throws Failure (exit 1, subject "--msaa") when `samples` is above GL_MAX_SAMPLES.
void require_msaa_supported(int samples);

}  // namespace inkfin
