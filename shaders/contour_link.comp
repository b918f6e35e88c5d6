#version 450 core
// The surface strokes' links (stroke_chains.h's input), every frame after the extraction: one
// invocation per triangle with a segment. A crossing on an edge continues in the triangle across
// that edge (GpuMesh::triangle_neighbours), in whichever of its segment's ends carries the same
// edge key; the pieces of one triangle's curved segment continue into each other. Deterministic:
// what links depends on the mesh and the crossings, not on the order slots were handed out.
layout(local_size_x = 64) in;

#include "contour_block.glsl"

layout(std430, binding = 1) readonly buffer TriangleBuffer {
    uint triangle_indices[];
};
#include "contour_segment.glsl"
layout(std430, binding = 2) readonly buffer SegmentBuffer {
    Segment segments[];
};
layout(std430, binding = 6) readonly buffer TriangleSegments {
    uint triangle_segment[];
};
layout(std430, binding = 7) readonly buffer TriangleNeighbours {
    uint triangle_neighbours[];  // 3 per triangle: across (v[k], v[k+1]), or 0xffffffff
};
layout(std430, binding = 8) writeonly buffer LinkBuffer {
    uvec2 links[];
};

const uint kNone = 0xffffffffu;

// The segment end in triangle t that lies on the edge named `key`, or kNone.
uint end_on_edge(uint t, uvec2 key, int pieces) {
    uint first = triangle_segment[t];
    if (first == kNone) return kNone;
    if (segments[first].edges.xy == key) return 2u * first;
    uint last = first + uint(pieces) - 1u;
    if (segments[last].edges.zw == key) return 2u * last + 1u;
    return kNone;
}

// Where the end of triangle t's stroke on edge `key` continues.
uint continuation(uint t, uvec2 key, int pieces) {
    if (key.y == kNone) return kNone;  // not an edge
    uint v[3] = uint[3](triangle_indices[3 * t], triangle_indices[3 * t + 1], triangle_indices[3 * t + 2]);
    for (int k = 0; k < 3; ++k) {
        uvec2 side = uvec2(min(v[k], v[(k + 1) % 3]), max(v[k], v[(k + 1) % 3]));
        if (side != key) continue;
        uint across = triangle_neighbours[3 * t + uint(k)];
        return across == kNone ? kNone : end_on_edge(across, key, pieces);
    }
    return kNone;
}

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    int pieces = max(contour.pieces, 1);
    for (uint t = gl_GlobalInvocationID.x; t < contour.triangle_count; t += stride) {
        uint first = triangle_segment[t];
        if (first == kNone) continue;
        uint last = first + uint(pieces) - 1u;
        uint at_start = continuation(t, segments[first].edges.xy, pieces);
        uint at_end = continuation(t, segments[last].edges.zw, pieces);
        for (uint s = first; s <= last; ++s)
            links[s] = uvec2(s == first ? at_start : 2u * (s - 1u) + 1u, s == last ? at_end : 2u * (s + 1u));
    }
}
