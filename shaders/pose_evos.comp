#version 450 core
// The fins' Edge Vertex Objects again from the posed welded vertices, as the bake builds them
// (tools/bake/evo.cpp): v0, v1, v2 and v3 (v2 again for an edge that is always drawn) and the
// normals at v0 and v1, read through EDGE's indices. Every frame of an animated file, after
// pose_vertices.comp; a still file keeps its baked EVOS.

layout(local_size_x = 64) in;

#include "pose_block.glsl"

layout(std430, binding = 0) readonly buffer Edges { uint edge_words[]; };            // EDGE: 8 per edge
layout(std430, binding = 1) readonly buffer PosedVertices { float posed_floats[]; }; // welded: 6 per vertex
layout(std430, binding = 2) writeonly buffer Evos { float evo_floats[]; };           // 18 per edge

const uint kEdgeAlwaysDraw = 32u;  // emesh::kEdgeAlwaysDraw

void copy3(uint to, uint vertex, uint offset) {
    for (uint k = 0u; k < 3u; ++k) evo_floats[to + k] = posed_floats[6u * vertex + offset + k];
}

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint e = gl_GlobalInvocationID.x; e < pose.edge_count; e += stride) {
        uint v0 = edge_words[8u * e], v1 = edge_words[8u * e + 1u], v2 = edge_words[8u * e + 2u];
        uint flags = edge_words[8u * e + 6u];
        uint v3 = (flags & kEdgeAlwaysDraw) != 0u ? v2 : edge_words[8u * e + 3u];
        uint o = 18u * e;
        copy3(o, v0, 0u);
        copy3(o + 3u, v1, 0u);
        copy3(o + 6u, v2, 0u);
        copy3(o + 9u, v3, 0u);
        copy3(o + 12u, v0, 3u);
        copy3(o + 15u, v1, 3u);
    }
}
