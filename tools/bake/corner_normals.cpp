// corner_normals.cpp — corners grouped per welded vertex by the normal they shade with.
//
// Most vertices need nothing: on a vertex that touches no hard edge and whose corners bring the
// same given normal (or none), every corner shades with VERT's normal. Only the others ("split
// candidates") are looked at corner by corner, each on its own, so they run on every core and the
// result does not depend on how many.
#include "corner_normals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "normals.h"
#include "parallel.h"
#include "vec3d.h"

namespace inkbake {
namespace {

constexpr uint8_t kOnHardEdge = 1;      // the vertex is an endpoint of a hard edge
constexpr uint8_t kNormalsDiffer = 2;   // its corners bring different given normals (or some none)

// The unit given normal of a corner, when it has a usable one (finite, not zero).
bool usable_given(const std::vector<uint32_t>& corner_given, const std::vector<Vec3f>& given, size_t corner, Vec3d& n) {
    if (corner_given.empty()) return false;
    const uint32_t i = corner_given[corner];
    if (i == kNoNormal || i >= given.size()) return false;
    const Vec3d g{given[i].x, given[i].y, given[i].z};
    const double l = length(g);
    if (!(l > 0) || !std::isfinite(l)) return false;
    n = (1.0 / l) * g;
    return true;
}

// Whether two corners surely bring the same given normal: the same index, or bit-identical
// values. (Anything else, two unusable ones included, is left to split_vertex to sort out.) The
// index test first: it decides nearly every corner of a smooth exported mesh without a look-up.
bool same_given(const std::vector<uint32_t>& corner_given, const std::vector<Vec3f>& given, size_t a, size_t b) {
    const uint32_t ia = corner_given[a], ib = corner_given[b];
    if (ia == ib) return true;
    if (ia >= given.size() || ib >= given.size()) return false;
    return std::memcmp(&given[ia], &given[ib], sizeof(Vec3f)) == 0;
}

uint32_t find_root(std::vector<uint32_t>& parent, uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

struct Scratch {  // per thread, reused across vertices
    std::vector<uint32_t> parent, group, reps, renumber;
    std::vector<Vec3d> normal, class_sum, group_sum;
    std::vector<uint8_t> has_given;
};

struct SplitInput {
    const std::vector<emesh::Vertex>& vertices;
    const std::vector<emesh::Triangle>& triangles;
    const EdgeGroups& groups;
    const std::vector<uint8_t>& hard_sides;  // per triangle, bit k: side k is on a hard edge
    const std::vector<uint32_t>& corner_given;
    const std::vector<Vec3f>& given;
};

// The render vertices of one split candidate `v`, whose corners are corners[0..k) (ascending):
// returns how many, writes each corner's local render vertex into `local` and the render
// vertices' normals into `normals` (when more than one).
uint32_t split_vertex(const SplitInput& in, uint32_t v, bool on_hard_edge, const uint32_t* corners, size_t k,
                      uint32_t* local, std::array<float, 3>* normals, Scratch& s) {
    const double same_cos = std::cos(kSameNormalRad);
    s.normal.assign(k, Vec3d{});
    s.has_given.assign(k, 0);
    bool any_auto = false;
    for (size_t i = 0; i < k; ++i) {
        s.has_given[i] = usable_given(in.corner_given, in.given, corners[i], s.normal[i]);
        any_auto |= !s.has_given[i];
    }
    if (any_auto) {
        // Auto smooth: corners joined across the non-hard manifold edges around v; a vertex on no
        // hard edge is one class.
        s.parent.resize(k);
        for (size_t i = 0; i < k; ++i) s.parent[i] = on_hard_edge ? uint32_t(i) : 0u;
        if (on_hard_edge) {
            for (size_t i = 0; i < k; ++i) {
                const uint32_t t = corners[i] / 3, c = corners[i] % 3;
                for (uint32_t side : {t * 3 + c, t * 3 + (c + 2) % 3}) {  // the two sides at v
                    if (in.hard_sides[side / 3] & (1u << (side % 3))) continue;
                    const uint32_t twin = in.groups.twin[side];
                    if (twin == emesh::kNoIndex) continue;
                    const emesh::Triangle& u = in.triangles[twin / 3];
                    const uint32_t j = u.v[0] == v ? 0 : u.v[1] == v ? 1 : 2;
                    const uint32_t* at = std::lower_bound(corners, corners + k, twin / 3 * 3 + j);
                    const uint32_t a = find_root(s.parent, uint32_t(i)), b = find_root(s.parent, uint32_t(at - corners));
                    if (a != b) s.parent[std::max(a, b)] = std::min(a, b);
                }
            }
        }
        s.class_sum.assign(k, Vec3d{});
        for (size_t i = 0; i < k; ++i) {
            const emesh::Triangle& tri = in.triangles[corners[i] / 3];
            const Vec3d p[3] = {position_of(in.vertices, tri.v[0]), position_of(in.vertices, tri.v[1]),
                                position_of(in.vertices, tri.v[2])};
            Vec3d share[3];
            const uint32_t c = corners[i] % 3;
            if (angle_weighted_corners(p, share) & (1u << c)) s.class_sum[find_root(s.parent, uint32_t(i))] += share[c];
        }
        for (size_t i = 0; i < k; ++i) {
            if (s.has_given[i]) continue;
            const Vec3d sum = s.class_sum[find_root(s.parent, uint32_t(i))];
            // A class of zero-area faces alone has no direction: it shades with VERT's normal.
            s.normal[i] = length(sum) > 0 ? normalized(sum) : normal_of(in.vertices, v);
        }
    }
    // Group by normal: a corner joins the first group whose first normal is within kSameNormalRad.
    s.reps.clear();
    s.group.resize(k);
    for (size_t i = 0; i < k; ++i) {
        uint32_t g = 0;
        while (g < s.reps.size() && !(dot(s.normal[i], s.normal[s.reps[g]]) >= same_cos)) ++g;
        if (g == s.reps.size()) s.reps.push_back(uint32_t(i));
        s.group[i] = g;
    }
    if (s.reps.size() == 1) {
        for (size_t i = 0; i < k; ++i) local[i] = 0;
        return 1;
    }
    s.group_sum.assign(s.reps.size(), Vec3d{});
    for (size_t i = 0; i < k; ++i) s.group_sum[s.group[i]] += s.normal[i];
    // Rounded to floats, two groups could still meet; RMAP allows no two render vertices of one
    // welded vertex with identical normals, so such groups merge (the later into the earlier).
    uint32_t count = 0;
    s.renumber.assign(s.reps.size(), 0);  // group -> render vertex
    for (size_t g = 0; g < s.reps.size(); ++g) {
        const Vec3d n = normalized(s.group_sum[g]);
        const std::array<float, 3> f = {float(n.x), float(n.y), float(n.z)};
        uint32_t r = 0;
        while (r < count && std::memcmp(normals[r].data(), f.data(), sizeof f) != 0) ++r;
        if (r == count) normals[count++] = f;
        s.renumber[g] = r;
    }
    for (size_t i = 0; i < k; ++i) local[i] = s.renumber[s.group[i]];
    return count;
}

}  // namespace

std::vector<uint32_t> corner_given_normals(const std::vector<emesh::Triangle>& triangles,
                                           const std::vector<SoupTriangle>& soup_triangles) {
    bool any = false;
    for (const SoupTriangle& t : soup_triangles)
        any |= t.n[0] != kNoNormal || t.n[1] != kNoNormal || t.n[2] != kNoNormal;
    if (!any) return {};
    std::vector<uint32_t> out(triangles.size() * 3, kNoNormal);
    parallel_chunks(triangles.size(), 1 << 16, [&](size_t begin, size_t end) {
        for (size_t t = begin; t < end; ++t)
            for (int k = 0; k < 3; ++k) {
                const uint32_t v = triangles[t].v[k];
                // Its own soup triangle, else (a re-split quad) the other triangle of its polygon.
                for (size_t u : {t, t - 1, t + 1}) {
                    if (u >= soup_triangles.size() || soup_triangles[u].polygon != soup_triangles[t].polygon) continue;
                    const SoupTriangle& src = soup_triangles[u];
                    const int j = src.v[0] == v ? 0 : src.v[1] == v ? 1 : src.v[2] == v ? 2 : -1;
                    if (j < 0) continue;
                    out[t * 3 + k] = src.n[j];
                    break;
                }
            }
    });
    return out;
}

RenderVertices split_render_vertices(const std::vector<emesh::Vertex>& vertices,
                                     const std::vector<emesh::Triangle>& triangles, const EdgeGroups& groups,
                                     const std::vector<uint8_t>& hard_edge, const std::vector<uint32_t>& corner_given,
                                     const std::vector<Vec3f>& given, BakeStats& stats) {
    const size_t nv = vertices.size(), nt = triangles.size();
    // 1. Hard sides, and the vertices on hard edges.
    std::vector<uint8_t> hard_sides(nt, 0), flags(nv, 0);
    for (size_t g = 0; g < groups.size(); ++g) {
        if (!hard_edge[g]) continue;
        for (uint32_t i = groups.offsets[g]; i < groups.offsets[g + 1]; ++i) {
            const uint32_t side = groups.sides[i];
            hard_sides[side / 3] |= uint8_t(1u << (side % 3));
        }
        const uint32_t side = groups.sides[groups.offsets[g]];
        const emesh::Triangle& t = triangles[side / 3];
        flags[t.v[side % 3]] |= kOnHardEdge;
        flags[t.v[(side % 3 + 1) % 3]] |= kOnHardEdge;
    }
    // 2. Vertices whose corners bring different given normals.
    if (!corner_given.empty()) {
        std::vector<uint32_t> first(nv, emesh::kNoIndex);
        for (size_t c = 0; c < nt * 3; ++c) {
            const uint32_t v = triangles[c / 3].v[c % 3];
            if (first[v] == emesh::kNoIndex) first[v] = uint32_t(c);
            else if (!(flags[v] & kNormalsDiffer) && !same_given(corner_given, given, first[v], c)) flags[v] |= kNormalsDiffer;
        }
    }
    // 3. The corners of the split candidates, by vertex, ascending.
    std::vector<uint32_t> candidate_of(nv, emesh::kNoIndex), candidates;
    for (uint32_t v = 0; v < nv; ++v)
        if (flags[v]) candidate_of[v] = uint32_t(candidates.size()), candidates.push_back(v);
    if (candidates.empty()) return {};
    std::vector<uint32_t> slot_begin(candidates.size() + 1, 0);
    for (size_t c = 0; c < nt * 3; ++c) {
        const uint32_t d = candidate_of[triangles[c / 3].v[c % 3]];
        if (d != emesh::kNoIndex) ++slot_begin[d + 1];
    }
    for (size_t d = 0; d < candidates.size(); ++d) slot_begin[d + 1] += slot_begin[d];
    std::vector<uint32_t> slot_corner(slot_begin.back());
    {
        std::vector<uint32_t> fill(slot_begin.begin(), slot_begin.end() - 1);
        for (size_t c = 0; c < nt * 3; ++c) {
            const uint32_t d = candidate_of[triangles[c / 3].v[c % 3]];
            if (d != emesh::kNoIndex) slot_corner[fill[d]++] = uint32_t(c);
        }
    }
    // 4. Each candidate on its own: how many render vertices, which corner uses which.
    const SplitInput in{vertices, triangles, groups, hard_sides, corner_given, given};
    std::vector<uint32_t> slot_local(slot_corner.size()), count(candidates.size());
    std::vector<std::array<float, 3>> slot_normal(slot_corner.size());  // a candidate's render normals, at its first slots
    parallel_chunks(candidates.size(), 1 << 12, [&](size_t begin, size_t end) {
        Scratch scratch;
        for (size_t d = begin; d < end; ++d) {
            const uint32_t b = slot_begin[d], k = slot_begin[d + 1] - b;
            count[d] = split_vertex(in, candidates[d], flags[candidates[d]] & kOnHardEdge, slot_corner.data() + b, k,
                                    slot_local.data() + b, slot_normal.data() + b, scratch);
        }
    });
    if (std::all_of(count.begin(), count.end(), [](uint32_t n) { return n == 1; })) return {};

    // 5. Render vertices in welded-vertex order.
    RenderVertices out;
    std::vector<uint32_t> base(nv + 1, 0);
    for (uint32_t v = 0; v < nv; ++v) base[v + 1] = base[v] + (candidate_of[v] == emesh::kNoIndex ? 1 : count[candidate_of[v]]);
    out.vertices.resize(base[nv]);
    out.map.resize(base[nv]);
    for (uint32_t v = 0; v < nv; ++v) {
        const uint32_t d = candidate_of[v];
        const uint32_t n = d == emesh::kNoIndex ? 1 : count[d];
        for (uint32_t j = 0; j < n; ++j) {
            emesh::Vertex& r = out.vertices[base[v] + j];
            std::memcpy(r.position, vertices[v].position, sizeof r.position);
            std::memcpy(r.normal, n == 1 ? vertices[v].normal : slot_normal[slot_begin[d] + j].data(), sizeof r.normal);
            out.map[base[v] + j] = v;
        }
        if (n > 1) ++stats.split_vertices;
    }
    out.triangles.resize(nt);
    for (size_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k) out.triangles[t].v[k] = base[triangles[t].v[k]];
    for (size_t s = 0; s < slot_corner.size(); ++s) out.triangles[slot_corner[s] / 3].v[slot_corner[s] % 3] += slot_local[s];
    stats.render_vertices = out.vertices.size();
    return out;
}

}  // namespace inkbake
