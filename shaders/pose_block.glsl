// The pose stage's uniforms (pose_vertices.comp, pose_evos.comp); runtime/uniform_blocks.h's
// PoseBlock in C++.
#include "uniform_bindings.glsl"

layout(std140, binding = INKFIN_POSE_BLOCK) uniform PoseBlock {
    uint vertex_count;  // the vertices this dispatch poses
    uint welded_count;  // VERT's count (a morph target's welded deltas are this many)
    uint influences;    // SKIN's K: influences per welded vertex
    uint target_count;  // morph targets
    uint render;        // 1: render vertices, through RMAP; 0: the welded vertices
    uint edge_count;    // pose_evos.comp
    uint has_field;     // 1: turn the drawn vertices' direction field with the skin
} pose;
