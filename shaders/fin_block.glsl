// The outline's own uniforms, one block for all three fin modes (fin_common.glsl) and fin.frag,
// beside frame_block.glsl's; runtime/uniform_blocks.h's FinBlock in C++.
#include "uniform_bindings.glsl"

layout(std140, binding = INKFIN_FIN_BLOCK) uniform FinBlock {
    float half_width;     // pixels
    float crease_cos;     // kCreaseByAngle: below this cosine of the face angle
    float depth_bias;     // NDC depth pulled toward the camera
    float stroke_period;  // pixels along the stroke per texture repeat
    int two_sided;        // creases from both sides (see fin_is_drawn)
    int crease_rule;      // kNoCreases, kBakedCreases or kCreaseByAngle
    uint first_edge;      // of the batch drawn (pulled fins), else 0
    uint edge_count;      // EDGE's count: the edge normals' level size
    float drop_facing;    // simplification: see silhouette_dropped (1: none)
    float simplify;       // S, 0..1 (simplify.glsl); 0 where the drop rule does not run
    uint simplify_levels; // SNRM's levels (0: nothing to blend)
    uint evo_from_edges;  // 1: a posed mesh's fins read through EDGE (fin_common.glsl's evo_from_edges)
} fins;
