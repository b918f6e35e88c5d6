// evo.cpp — EVOs from edges and vertices.
#include "evo.h"

#include <cstring>

#include "parallel.h"

namespace inkbake {

std::vector<emesh::Evo> build_evos(const std::vector<emesh::Edge>& edges, const std::vector<emesh::Vertex>& vertices) {
    std::vector<emesh::Evo> evos(edges.size());
    // Pure gathers into disjoint ranges: the biggest array of the file, split across the cores.
    parallel_chunks(edges.size(), 1 << 16, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            const emesh::Edge& e = edges[i];
            emesh::Evo& o = evos[i];
            const uint32_t v3 = (e.flags & emesh::kEdgeAlwaysDraw) ? e.v2 : e.v3;
            std::memcpy(o.v0, vertices[e.v0].position, 12);
            std::memcpy(o.v1, vertices[e.v1].position, 12);
            std::memcpy(o.v2, vertices[e.v2].position, 12);
            std::memcpy(o.v3, vertices[v3].position, 12);
            std::memcpy(o.n0, vertices[e.v0].normal, 12);
            std::memcpy(o.n1, vertices[e.v1].normal, 12);
        }
    });
    return evos;
}

}  // namespace inkbake
