// topology.cpp — edges by counting sort on the smaller vertex id: O(V + T), no hashing.
#include "topology.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "parallel.h"

namespace inkbake {

EdgeGroups group_edges(const std::vector<emesh::Triangle>& triangles, size_t vertex_count) {
    const size_t side_count = triangles.size() * 3;
    // Bucket every side by its smaller endpoint (counting sort, stable in side order).
    std::vector<uint32_t> bucket_start(vertex_count + 1, 0);
    for (const emesh::Triangle& t : triangles)
        for (int k = 0; k < 3; ++k) {
            uint32_t a = t.v[k], b = t.v[(k + 1) % 3];
            ++bucket_start[(a < b ? a : b) + 1];
        }
    for (size_t i = 0; i < vertex_count; ++i) bucket_start[i + 1] += bucket_start[i];
    std::vector<uint32_t> bucketed(side_count);
    {
        std::vector<uint32_t> fill(bucket_start.begin(), bucket_start.end() - 1);
        for (size_t s = 0; s < side_count; ++s) {
            const emesh::Triangle& t = triangles[s / 3];
            uint32_t a = t.v[s % 3], b = t.v[(s % 3 + 1) % 3];
            bucketed[fill[a < b ? a : b]++] = uint32_t(s);
        }
    }
    auto other_end = [&](uint32_t s, uint32_t lo) {
        const emesh::Triangle& t = triangles[s / 3];
        uint32_t a = t.v[s % 3], b = t.v[(s % 3 + 1) % 3];
        return a == lo ? b : a;
    };
    // Within a bucket (a vertex's few neighbours), a stable sort by the larger endpoint keeps side
    // order for equal keys; buckets are small, so this stays linear in practice.
    EdgeGroups g;
    g.sides.resize(side_count);
    g.side_to_group.resize(side_count);
    g.offsets.reserve(side_count / 2 + 2);
    for (size_t lo = 0; lo < vertex_count; ++lo) {
        uint32_t* begin = bucketed.data() + bucket_start[lo];
        uint32_t* end = bucketed.data() + bucket_start[lo + 1];
        if (end - begin > 32) {  // a high-valence vertex: keep it O(k log k)
            std::stable_sort(begin, end, [&](uint32_t x, uint32_t y) {
                return other_end(x, uint32_t(lo)) < other_end(y, uint32_t(lo));
            });
        } else {
            for (uint32_t* i = begin + 1; i < end; ++i) {
                uint32_t s = *i, key = other_end(s, uint32_t(lo));
                uint32_t* j = i;
                for (; j > begin && other_end(*(j - 1), uint32_t(lo)) > key; --j) *j = *(j - 1);
                *j = s;
            }
        }
        for (uint32_t* i = begin; i < end;) {
            uint32_t key = other_end(*i, uint32_t(lo));
            const uint32_t group = uint32_t(g.offsets.size());
            g.offsets.push_back(uint32_t(i - bucketed.data()));
            for (; i < end && other_end(*i, uint32_t(lo)) == key; ++i) {
                g.sides[size_t(i - bucketed.data())] = *i;
                g.side_to_group[*i] = group;
            }
        }
    }
    g.offsets.push_back(uint32_t(side_count));
    return g;
}

namespace {

void face_normal(const std::vector<emesh::Vertex>& vs, const emesh::Triangle& t, double n[3]) {
    const float* a = vs[t.v[0]].position;
    const float* b = vs[t.v[1]].position;
    const float* c = vs[t.v[2]].position;
    const double e1[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
    const double e2[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
}

struct EdgeCounts {
    uint64_t diagonal = 0, boundary = 0, inconsistent = 0, nonmanifold = 0, crease = 0;
};

emesh::Edge edge_of_group(const EdgeGroups& groups, size_t g, const std::vector<emesh::Triangle>& triangles,
                          const std::vector<uint8_t>& input_edge_mask, const std::vector<emesh::Vertex>& vertices,
                          double cos_crease, EdgeCounts& counts) {
    const uint32_t first = groups.offsets[g], count = groups.offsets[g + 1] - first;
    const uint32_t s0 = groups.sides[first];
    const emesh::Triangle& t0 = triangles[s0 / 3];
    const uint32_t k0 = s0 % 3;
    emesh::Edge e;
    e.v0 = t0.v[k0];
    e.v1 = t0.v[(k0 + 1) % 3];
    e.v2 = t0.v[(k0 + 2) % 3];
    e.f0 = s0 / 3;
    e.v3 = emesh::kNoIndex;
    e.f1 = emesh::kNoIndex;
    e.face_count = count;
    e.flags = 0;
    bool input_edge = false;
    for (uint32_t i = first; i < first + count; ++i) {
        const uint32_t s = groups.sides[i];
        if (input_edge_mask[s / 3] & (1u << (s % 3))) input_edge = true;
    }
    if (!input_edge) {
        e.flags |= emesh::kEdgeDiagonal;
        ++counts.diagonal;
    }
    if (count == 1) {
        e.flags |= emesh::kEdgeBoundary | emesh::kEdgeAlwaysDraw;
        ++counts.boundary;
        return e;
    }
    const uint32_t s1 = groups.sides[first + 1];
    const emesh::Triangle& t1 = triangles[s1 / 3];
    const uint32_t k1 = s1 % 3;
    e.f1 = s1 / 3;
    e.v3 = t1.v[(k1 + 2) % 3];
    if (t1.v[k1] == e.v0) {  // both faces run v0 -> v1: their windings disagree
        e.flags |= emesh::kEdgeInconsistent;
        ++counts.inconsistent;
    }
    if (count > 2) {
        e.flags |= emesh::kEdgeNonManifold | emesh::kEdgeAlwaysDraw;
        ++counts.nonmanifold;
        return e;
    }
    double na[3], nb[3];
    face_normal(vertices, t0, na);
    face_normal(vertices, t1, nb);
    const double la = std::sqrt(na[0] * na[0] + na[1] * na[1] + na[2] * na[2]);
    const double lb = std::sqrt(nb[0] * nb[0] + nb[1] * nb[1] + nb[2] * nb[2]);
    if (la > 0 && lb > 0) {
        double c = (na[0] * nb[0] + na[1] * nb[1] + na[2] * nb[2]) / (la * lb);
        // A consistently wound pair traverses the edge in opposite directions; if the
        // windings disagree, one normal points the other way, so compare with its reverse.
        if (e.flags & emesh::kEdgeInconsistent) c = -c;
        if (c < cos_crease) {
            e.flags |= emesh::kEdgeCrease;
            ++counts.crease;
        }
    }
    return e;
}

}  // namespace

EdgeList build_edges(const EdgeGroups& groups, const std::vector<emesh::Triangle>& triangles,
                     const std::vector<uint8_t>& input_edge_mask, const std::vector<emesh::Vertex>& vertices,
                     float crease_angle_deg, BakeStats& stats) {
    const double cos_crease = std::cos(double(crease_angle_deg) * M_PI / 180.0);
    // Each edge depends only on its own group, so halves of the list are built on separate
    // cores; the list is not zeroed first, so its pages are first touched there too.
    EdgeList edges(groups.size());
    std::mutex stats_mutex;
    parallel_chunks(groups.size(), 1 << 16, [&](size_t begin, size_t end) {
        EdgeCounts counts;
        for (size_t g = begin; g < end; ++g)
            edges[g] = edge_of_group(groups, g, triangles, input_edge_mask, vertices, cos_crease, counts);
        std::lock_guard<std::mutex> lock(stats_mutex);
        stats.diagonal_edges += counts.diagonal;
        stats.boundary_edges += counts.boundary;
        stats.inconsistent_edges += counts.inconsistent;
        stats.nonmanifold_edges += counts.nonmanifold;
        stats.crease_edges += counts.crease;
    });
    return edges;
}

}  // namespace inkbake
