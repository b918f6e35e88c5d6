// topology.cpp — edges by counting sort on the smaller vertex id: O(V + T), no hashing, on
// every core.
#include "topology.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <mutex>

#include "parallel.h"
#include "uninitialized_allocator.h"

namespace inkbake {

namespace {

// Contiguous ranges of smaller-endpoint vertex ids, one per thread. Every pass below works on
// the sides whose smaller endpoint lies in its range, so threads never write the same bucket.
std::vector<size_t> vertex_ranges(size_t vertex_count) {
    const size_t parts = std::max<size_t>(1, std::min<size_t>(bake_threads(), vertex_count >> 16));
    std::vector<size_t> bounds(parts + 1);
    for (size_t i = 0; i <= parts; ++i) bounds[i] = vertex_count * i / parts;
    return bounds;
}

// Calls f(side, lo, hi) for every triangle side whose smaller endpoint lo is in [lo_begin, lo_end),
// in side order. Each thread reads all the triangles (a sequential read) to find its own sides.
template <class F>
void for_each_side(const std::vector<emesh::Triangle>& triangles, size_t lo_begin, size_t lo_end, F&& f) {
    for (size_t t = 0; t < triangles.size(); ++t)
        for (uint32_t k = 0; k < 3; ++k) {
            const uint32_t a = triangles[t].v[k], b = triangles[t].v[(k + 1) % 3];
            const uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
            if (lo >= lo_begin && lo < lo_end) f(uint32_t(t * 3 + k), lo, hi);
        }
}

inline uint32_t hi_of(uint64_t key) { return uint32_t(key >> 32); }
inline uint32_t side_of(uint64_t key) { return uint32_t(key); }

}  // namespace

EdgeGroups group_edges(const std::vector<emesh::Triangle>& triangles, size_t vertex_count) {
    const size_t side_count = triangles.size() * 3;
    const std::vector<size_t> ranges = vertex_ranges(vertex_count);
    const size_t parts = ranges.size() - 1;
    auto each_range = [&](const std::function<void(size_t part, size_t lo_begin, size_t lo_end)>& work) {
        parallel_chunks(parts, 1, [&](size_t begin, size_t end) {
            for (size_t r = begin; r < end; ++r) work(r, ranges[r], ranges[r + 1]);
        });
    };
    // 1. Bucket every side by its smaller endpoint: count, then a prefix sum.
    std::vector<uint32_t> bucket_start(vertex_count + 1, 0);
    each_range([&](size_t, size_t b, size_t e) {
        for_each_side(triangles, b, e, [&](uint32_t, uint32_t lo, uint32_t) { ++bucket_start[lo + 1]; });
    });
    for (size_t i = 0; i < vertex_count; ++i) bucket_start[i + 1] += bucket_start[i];
    // 2. Scatter (larger endpoint, side) keys into the buckets, in side order.
    std::vector<uint64_t, UninitializedAllocator<uint64_t>> keys(side_count);
    {
        std::vector<uint32_t> fill(bucket_start.begin(), bucket_start.end() - 1);
        each_range([&](size_t, size_t b, size_t e) {
            for_each_side(triangles, b, e,
                          [&](uint32_t s, uint32_t lo, uint32_t hi) { keys[fill[lo]++] = uint64_t(hi) << 32 | s; });
        });
    }
    // 3. Sort each bucket by its keys: by larger endpoint, then side, which is the order a stable
    //    sort by larger endpoint would give. A vertex has few neighbours, so insertion sort; a
    //    high-valence vertex gets std::sort to stay O(k log k). Count the groups of each range.
    std::vector<size_t> groups_in(parts + 1, 0);
    each_range([&](size_t part, size_t b, size_t e) {
        size_t groups = 0;
        for (size_t lo = b; lo < e; ++lo) {
            uint64_t* begin = keys.data() + bucket_start[lo];
            uint64_t* end = keys.data() + bucket_start[lo + 1];
            if (end - begin > 32) {
                std::sort(begin, end);
            } else {
                for (uint64_t* i = begin + 1; i < end; ++i) {
                    const uint64_t key = *i;
                    uint64_t* j = i;
                    for (; j > begin && *(j - 1) > key; --j) *j = *(j - 1);
                    *j = key;
                }
            }
            for (uint64_t* i = begin; i < end; ++i) groups += i == begin || hi_of(*i) != hi_of(*(i - 1));
        }
        groups_in[part + 1] = groups;
    });
    for (size_t r = 0; r < parts; ++r) groups_in[r + 1] += groups_in[r];
    // 4. Number the groups: each range starts where the ranges before it left off.
    EdgeGroups g;
    g.sides.resize(side_count);
    g.twin.resize(side_count);
    g.offsets.resize(groups_in[parts] + 1);
    each_range([&](size_t part, size_t b, size_t e) {
        uint32_t group = uint32_t(groups_in[part]);
        for (size_t lo = b; lo < e; ++lo)
            for (uint32_t i = bucket_start[lo]; i < bucket_start[lo + 1]; ++i) {
                if (i == bucket_start[lo] || hi_of(keys[i]) != hi_of(keys[i - 1])) g.offsets[group++] = i;
                g.sides[i] = side_of(keys[i]);
            }
    });
    g.offsets.back() = uint32_t(side_count);
    // 5. Pair the sides of manifold edges.
    parallel_chunks(g.size(), 1 << 16, [&](size_t begin, size_t end) {
        for (size_t group = begin; group < end; ++group) {
            const uint32_t first = g.offsets[group], last = g.offsets[group + 1];
            const bool manifold = last - first == 2;
            for (uint32_t i = first; i < last; ++i)
                g.twin[g.sides[i]] = manifold ? g.sides[first + last - 1 - i] : emesh::kNoIndex;
        }
    });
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
