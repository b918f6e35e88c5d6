#version 450 core
// The fins' Edge Vertex Objects again from the posed welded vertices (evo_from_edges.glsl), for
// paper fins, which expand EVOs into corners; pulled and geometry fins read EDGE themselves.
// After pose_vertices.comp; a still file keeps its baked EVOS.

layout(local_size_x = 64) in;

#include "pose_block.glsl"

struct Evo {
    vec3 v0, v1, v2, v3, n0, n1;
};
#include "evo_from_edges.glsl"

layout(std430, binding = 2) writeonly buffer Evos { float evo_floats[]; };  // 18 per edge

void store3(uint at, vec3 v) {
    evo_floats[at] = v.x;
    evo_floats[at + 1u] = v.y;
    evo_floats[at + 2u] = v.z;
}

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint e = gl_GlobalInvocationID.x; e < pose.edge_count; e += stride) {
        Evo evo = evo_from_edges(e);
        uint o = 18u * e;
        store3(o, evo.v0);
        store3(o + 3u, evo.v1);
        store3(o + 6u, evo.v2);
        store3(o + 9u, evo.v3);
        store3(o + 12u, evo.n0);
        store3(o + 15u, evo.n1);
    }
}
