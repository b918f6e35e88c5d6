// An Edge Vertex Object read through EDGE's indices from posed welded vertices, as the bake
// builds it (tools/bake/evo.cpp): v0, v1, v2, v3 (v2 again on an edge that is always drawn), the
// normals at v0 and v1. The one definition of that rule on the GPU: the fins of a posed mesh read
// their EVOs so (fin_common.glsl, fins.evo_from_edges), the outline's segments read them so
// (outline_extract.comp), and pose_evos.comp writes them so for paper fins. Needs `struct Evo`
// (fin_rule.glsl, or the includer's own).
layout(std430, binding = 7) readonly buffer FinEdges {
    uint fin_edge_words[];  // EDGE: 8 per edge
};
layout(std430, binding = 8) readonly buffer FinVertices {
    float fin_vertex_floats[];  // the posed welded vertices: 6 per vertex
};
const uint kEdgeAlwaysDrawBit = 32u;  // emesh::kEdgeAlwaysDraw

vec3 fin_vertex_vec3(uint vertex, uint offset) {
    uint at = 6u * vertex + offset;
    return vec3(fin_vertex_floats[at], fin_vertex_floats[at + 1u], fin_vertex_floats[at + 2u]);
}

Evo evo_from_edges(uint edge) {
    uint v0 = fin_edge_words[8u * edge], v1 = fin_edge_words[8u * edge + 1u], v2 = fin_edge_words[8u * edge + 2u];
    uint v3 = (fin_edge_words[8u * edge + 6u] & kEdgeAlwaysDrawBit) != 0u ? v2 : fin_edge_words[8u * edge + 3u];
    return Evo(fin_vertex_vec3(v0, 0u), fin_vertex_vec3(v1, 0u), fin_vertex_vec3(v2, 0u), fin_vertex_vec3(v3, 0u),
               fin_vertex_vec3(v0, 3u), fin_vertex_vec3(v1, 3u));
}
