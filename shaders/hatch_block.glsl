// The hatch pass's own uniforms (hatch.frag), beside frame_block.glsl's;
// runtime/uniform_blocks.h's HatchBlock in C++.
#include "uniform_bindings.glsl"

layout(std140, binding = INKFIN_HATCH_BLOCK) uniform HatchBlock {
    int two_sided;    // as fill.frag: an open mesh's inside is lit as its other side
    float band;       // the gray band: 0 <= n.l - alpha < band
    float frequency;  // stripes per world unit
} hatch;
