// blend_normals.comp's uniforms; runtime/uniform_blocks.h's BlendBlock in C++.
#include "uniform_bindings.glsl"

layout(std140, binding = INKFIN_BLEND_BLOCK) uniform BlendBlock {
    uint vertex_count;
    float simplify;        // S, 0..1 (simplify.glsl)
    uint simplify_levels;  // SNRM's levels (0: nothing to blend)
} blend;
