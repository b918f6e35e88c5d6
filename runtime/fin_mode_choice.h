// The fin mode used when --fins is not given, from the GL_RENDERER string alone (GL-free, so the
// rule is unit-tested with real renderer names). The three modes give the same pixels; what
// differs is speed. On Mesa's software renderers (llvmpipe, softpipe) the geometry shader is
// fastest at every size the benchmark runs (1.2 to 1.9 times faster than pulled fins, 5,856 to 6M
// triangles, docs/bench.md), so they get it; GPUs get vertex pulling, the usual choice there
// (their geometry-shader cost varies by vendor; not measured here).
#pragma once

#include <string_view>

#include "inkfin/render.h"

namespace inkfin {

inline FinMode fin_mode_for_renderer(std::string_view gl_renderer) {
    // Mesa names them first ("llvmpipe (LLVM 15.0.6, 256 bits)"); a GPU driver built with LLVM
    // ("AMD Radeon ... (radeonsi, ..., LLVM 15.0.7, ...)") mentions LLVM but not llvmpipe.
    const bool software = gl_renderer.find("llvmpipe") != std::string_view::npos ||
                          gl_renderer.find("softpipe") != std::string_view::npos;
    return software ? FinMode::geometry : FinMode::pulled;
}

}  // namespace inkfin
