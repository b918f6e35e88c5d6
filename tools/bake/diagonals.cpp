// diagonals.cpp — re-splitting quads whose diagonals collide.
#include "diagonals.h"

#include <algorithm>

#include "vec3d.h"

namespace inkbake {
namespace {

// The triangle (a, b, c)'s normal, its length twice the area.
Vec3d face_normal(const std::vector<emesh::Vertex>& vs, uint32_t a, uint32_t b, uint32_t c) {
    const Vec3d p = position_of(vs, a);
    return cross(position_of(vs, b) - p, position_of(vs, c) - p);
}

// Whether an edge between a and b exists: groups are sorted by (min, max) vertex.
bool edge_exists(const EdgeGroups& g, const std::vector<emesh::Triangle>& tris, uint32_t a, uint32_t b) {
    const std::pair<uint32_t, uint32_t> key{std::min(a, b), std::max(a, b)};
    auto key_of = [&](size_t group) {
        const uint32_t s = g.sides[g.offsets[group]];
        const emesh::Triangle& t = tris[s / 3];
        const uint32_t x = t.v[s % 3], y = t.v[(s % 3 + 1) % 3];
        return std::make_pair(std::min(x, y), std::max(x, y));
    };
    size_t lo = 0, hi = g.size();
    while (lo < hi) {
        const size_t mid = (lo + hi) / 2;
        if (key_of(mid) < key) lo = mid + 1;
        else hi = mid;
    }
    return lo < g.size() && key_of(lo) == key;
}

}  // namespace

size_t resolve_diagonal_collisions(std::vector<emesh::Triangle>& tris, std::vector<uint8_t>& mask,
                                   const std::vector<uint32_t>& polygon_of, const std::vector<emesh::Vertex>& vertices,
                                   EdgeGroups& groups) {
    auto is_quad_pair = [&](uint32_t t, uint32_t u) {
        // A quad left exactly two consecutive triangles of one polygon.
        const uint32_t lo = std::min(t, u), hi = std::max(t, u);
        if (hi != lo + 1 || polygon_of[lo] != polygon_of[hi]) return false;
        if (lo > 0 && polygon_of[lo - 1] == polygon_of[lo]) return false;
        if (hi + 1 < polygon_of.size() && polygon_of[hi + 1] == polygon_of[hi]) return false;
        return true;
    };
    size_t resplit = 0;
    for (size_t g = 0; g < groups.size(); ++g) {
        const uint32_t first = groups.offsets[g], count = groups.offsets[g + 1] - first;
        if (count <= 2) continue;
        std::vector<uint32_t> seen_polygons;  // each quad has two sides here: visit it once
        for (uint32_t i = first; i < first + count; ++i) {
            const uint32_t side = groups.sides[i], t = side / 3, k = side % 3;
            if (mask[t] & (1u << k)) continue;  // a side of the input polygon, not a diagonal
            if (std::find(seen_polygons.begin(), seen_polygons.end(), polygon_of[t]) != seen_polygons.end()) continue;
            seen_polygons.push_back(polygon_of[t]);
            // The quad's other triangle holds the same diagonal, the other way round.
            const emesh::Triangle tri = tris[t];
            const uint32_t d = tri.v[k], e = tri.v[(k + 1) % 3], p = tri.v[(k + 2) % 3];
            uint32_t u = emesh::kNoIndex, q = emesh::kNoIndex;
            for (uint32_t cand : {t - 1, t + 1}) {
                if (cand >= tris.size() || !is_quad_pair(t, cand)) continue;
                for (int j = 0; j < 3; ++j)
                    if (tris[cand].v[j] == e && tris[cand].v[(j + 1) % 3] == d) {
                        u = cand;
                        q = tris[cand].v[(j + 2) % 3];
                    }
            }
            if (u == emesh::kNoIndex) continue;
            if (seen_polygons.size() == 1) continue;  // the first quad on this edge keeps its split
            // The quad runs d -> q -> e -> p; split it along q - p instead.
            if (edge_exists(groups, tris, q, p)) continue;
            const Vec3d before = face_normal(vertices, d, e, p), before2 = face_normal(vertices, e, d, q);
            const Vec3d n1 = face_normal(vertices, q, e, p), n2 = face_normal(vertices, p, d, q);
            const Vec3d sum = before + before2;
            if (!(dot(n1, sum) > 0 && dot(n2, sum) > 0)) continue;  // the other split folds over
            tris[t] = emesh::Triangle{{q, e, p}};
            tris[u] = emesh::Triangle{{p, d, q}};
            mask[t] = mask[u] = 0b011;  // both new triangles: two quad sides, then the diagonal
            ++resplit;
        }
    }
    if (resplit) groups = group_edges(tris, vertices.size());
    return resplit;
}

}  // namespace inkbake
