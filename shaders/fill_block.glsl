// The fill pass's own uniforms (fill.vert, fill.frag), beside frame_block.glsl's;
// runtime/uniform_blocks.h's FillBlock in C++.
#include "uniform_bindings.glsl"

layout(std140, binding = INKFIN_FILL_BLOCK) uniform FillBlock {
    int two_sided;  // the mesh has boundaries: its inside can be seen
} fill;
