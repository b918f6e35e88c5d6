// evo.cpp — EVOs from edges and vertices.
#include "evo.h"

#include <cstring>

namespace inkbake {

void write_evos(const EdgeList& edges, const std::vector<emesh::Vertex>& vertices, size_t first,
                size_t count, emesh::Evo* out) {
    for (size_t i = 0; i < count; ++i) {
        const emesh::Edge& e = edges[first + i];
        emesh::Evo& o = out[i];
        const uint32_t v3 = (e.flags & emesh::kEdgeAlwaysDraw) ? e.v2 : e.v3;
        std::memcpy(o.v0, vertices[e.v0].position, 12);
        std::memcpy(o.v1, vertices[e.v1].position, 12);
        std::memcpy(o.v2, vertices[e.v2].position, 12);
        std::memcpy(o.v3, vertices[v3].position, 12);
        std::memcpy(o.n0, vertices[e.v0].normal, 12);
        std::memcpy(o.n1, vertices[e.v1].normal, 12);
    }
}

std::vector<emesh::Evo> build_evos(const EdgeList& edges, const std::vector<emesh::Vertex>& vertices) {
    std::vector<emesh::Evo> evos(edges.size());
    write_evos(edges, vertices, 0, edges.size(), evos.data());
    return evos;
}

}  // namespace inkbake
