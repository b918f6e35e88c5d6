// orientation.cpp — breadth-first propagation of winding across manifold edges.
#include "orientation.h"

namespace inkbake {
namespace {

// True when triangle side s runs from the edge's smaller vertex to its larger one.
inline bool runs_up(const std::vector<emesh::Triangle>& tris, uint32_t s) {
    const emesh::Triangle& t = tris[s / 3];
    return t.v[s % 3] < t.v[(s % 3 + 1) % 3];
}

double signed_volume_term(const std::vector<emesh::Vertex>& vs, const emesh::Triangle& t) {
    const float* a = vs[t.v[0]].position;
    const float* b = vs[t.v[1]].position;
    const float* c = vs[t.v[2]].position;
    return double(a[0]) * (double(b[1]) * c[2] - double(b[2]) * c[1]) -
           double(a[1]) * (double(b[0]) * c[2] - double(b[2]) * c[0]) +
           double(a[2]) * (double(b[0]) * c[1] - double(b[1]) * c[0]);
}

}  // namespace

OrientationResult orient_triangles(const EdgeGroups& groups, std::vector<emesh::Triangle>& triangles,
                                   std::vector<uint8_t>& input_edge_mask,
                                   const std::vector<emesh::Vertex>& vertices, bool repair) {
    OrientationResult result;
    for (size_t g = 0; g < groups.size(); ++g) {
        if (groups.offsets[g + 1] - groups.offsets[g] != 2) continue;
        const uint32_t a = groups.sides[groups.offsets[g]], b = groups.sides[groups.offsets[g] + 1];
        if (runs_up(triangles, a) == runs_up(triangles, b)) ++result.inconsistent_edges;
    }

    const size_t n = triangles.size();
    std::vector<int8_t> flip(n, -1);  // -1: not reached yet; 0 keep; 1 reverse
    // The breadth-first queue: once a component is done, it holds exactly its triangles.
    std::vector<uint32_t> queue;
    queue.reserve(n);
    for (size_t seed = 0; seed < n; ++seed) {
        if (flip[seed] != -1) continue;
        ++result.components;
        flip[seed] = 0;
        queue.assign(1, uint32_t(seed));
        bool closed = true;
        size_t flips = 0;
        for (size_t q = 0; q < queue.size(); ++q) {
            const uint32_t t = queue[q];
            flips += size_t(flip[t]);
            for (uint32_t k = 0; k < 3; ++k) {
                const uint32_t side = t * 3 + k, other = groups.twin[side];
                if (other == emesh::kNoIndex) {  // a boundary or non-manifold edge
                    closed = false;
                    continue;
                }
                const uint32_t u = other / 3;
                if (flip[u] != -1) continue;
                // Consistent neighbours traverse the shared edge in opposite directions.
                const bool same_direction = runs_up(triangles, side) == runs_up(triangles, other);
                flip[u] = int8_t(flip[t] ^ (same_direction ? 1 : 0));
                queue.push_back(u);
            }
        }
        // Reverse as few triangles as possible, unless a closed component needs to face out.
        bool invert = flips * 2 > queue.size();
        if (closed) {
            double volume = 0;
            for (uint32_t t : queue) volume += (flip[t] ? -1.0 : 1.0) * signed_volume_term(vertices, triangles[t]);
            invert = volume < 0;
        }
        if (invert)
            for (uint32_t t : queue) flip[t] ^= 1;
    }
    if (!repair) {
        for (size_t t = 0; t < n; ++t)
            if (flip[t]) {
                result.reversed.resize(n, 0);
                result.reversed[t] = 1;
            }
        return result;
    }
    for (size_t t = 0; t < n; ++t) {
        if (!flip[t]) continue;
        std::swap(triangles[t].v[1], triangles[t].v[2]);
        // (a,b,c) -> (a,c,b): side 0 (ab) becomes side 2 (ba), side 2 (ca) becomes side 0 (ac).
        const uint8_t m = input_edge_mask[t];
        input_edge_mask[t] = uint8_t((m & 2) | ((m & 1) << 2) | ((m & 4) >> 2));
        ++result.flipped;
    }
    return result;
}

}  // namespace inkbake
