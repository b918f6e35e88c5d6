// crease_candidates.cpp — side planes of the angle candidates, then the runs.
#include "crease_candidates.h"

#include <algorithm>
#include <cmath>

#include "crease_runs.h"
#include "vec3d.h"

namespace inkbake {
namespace {

double segment_distance(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
    const Vec3d ab = b - a;
    const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
    return length(p - (a + t * ab));
}

struct SideWalk {
    const EdgeGroups& groups;
    const std::vector<emesh::Triangle>& triangles;
    const std::vector<emesh::Vertex>& vertices;
    const std::vector<uint8_t>& candidate_sides;  // per triangle, bit k: side k is on a candidate
    std::vector<uint32_t> stamp;                  // per triangle: the walk that last reached it
    uint32_t walk = 0;
    std::vector<uint32_t> queue;

    Vec3d corner(uint32_t t, int k) const { return position_of(vertices, triangles[t].v[k]); }
    Vec3d centroid(uint32_t t) const { return (1.0 / 3.0) * (corner(t, 0) + corner(t, 1) + corner(t, 2)); }
    Vec3d twice_area_normal(uint32_t t) const { return cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0)); }

    // The area-weighted centroid of the faces on `from`'s side of the edge a-b (the side where
    // dot(c - a, toward) > 0), within |b - a| of it, reached from `from` across non-candidates.
    Vec3d side_centroid(uint32_t from, uint32_t other, const Vec3d& a, const Vec3d& b, const Vec3d& toward) {
        ++walk;
        const double reach = length(b - a);
        queue.assign(1, from);
        stamp[from] = stamp[other] = walk;
        Vec3d sum;
        double area = 0;
        for (size_t i = 0; i < queue.size() && i < kMaxSideFaces; ++i) {
            const uint32_t t = queue[i];
            const double w = length(twice_area_normal(t));
            sum += w * centroid(t);
            area += w;
            for (uint32_t k = 0; k < 3; ++k) {
                if (candidate_sides[t] & (1u << k)) continue;
                const uint32_t twin = groups.twin[t * 3 + k];
                if (twin == emesh::kNoIndex || stamp[twin / 3] == walk) continue;
                const uint32_t u = twin / 3;
                stamp[u] = walk;
                const Vec3d c = centroid(u);
                if (segment_distance(c, a, b) <= reach && dot(c - a, toward) > 0) queue.push_back(u);
            }
        }
        return area > 0 ? (1.0 / area) * sum : centroid(from);
    }
};

}  // namespace

std::vector<uint8_t> select_edge_creases(const EdgeList& edges, const EdgeGroups& groups,
                                         const std::vector<emesh::Triangle>& triangles,
                                         const std::vector<emesh::Vertex>& vertices, float crease_angle_deg,
                                         double min_length) {
    std::vector<uint8_t> candidate_sides(triangles.size(), 0);
    bool any = false;
    for (size_t g = 0; g < edges.size(); ++g) {
        if (!(edges[g].flags & emesh::kEdgeCrease)) continue;
        any = true;
        for (uint32_t i = groups.offsets[g]; i < groups.offsets[g + 1]; ++i)
            candidate_sides[groups.sides[i] / 3] |= uint8_t(1u << (groups.sides[i] % 3));
    }
    std::vector<uint8_t> per_edge(edges.size(), 0);
    if (!any) return per_edge;
    if (!(min_length > 0)) {  // the plain angle rule
        for (size_t e = 0; e < edges.size(); ++e) per_edge[e] = (edges[e].flags & emesh::kEdgeCrease) != 0;
        return per_edge;
    }

    SideWalk sides{groups, triangles, vertices, candidate_sides, std::vector<uint32_t>(triangles.size(), 0), 0, {}};
    const double cos_crease = std::cos(double(crease_angle_deg) * M_PI / 180.0);
    std::vector<CreaseCandidate> candidates;
    std::vector<uint32_t> edge_of;
    for (uint32_t e = 0; e < edges.size(); ++e) {
        const emesh::Edge& edge = edges[e];
        if (!(edge.flags & emesh::kEdgeCrease)) continue;
        const Vec3d p0 = position_of(vertices, edge.v0), p1 = position_of(vertices, edge.v1);
        // f0 is (v0, v1, v2) in its own winding, f1 (v1, v0, v3): their normals as SPEC.md's EVOs,
        // with a side point in place of v2 and v3 for the side planes.
        const Vec3d n0 = cross(p1 - p0, position_of(vertices, edge.v2) - p0);
        bool noise = false;
        if (!(edge.flags & emesh::kEdgeInconsistent)) {
            // The two sides are split by the plane through the edge halfway between the faces:
            // f0's side is where its inward direction t0 leads more than f1's, t1.
            const Vec3d dir = normalized(p1 - p0);
            auto inward = [&](uint32_t v) {
                const Vec3d d = position_of(vertices, v) - p0;
                return normalized(d - dot(d, dir) * dir);
            };
            const Vec3d toward0 = inward(edge.v2) - inward(edge.v3);
            const Vec3d q0 = sides.side_centroid(edge.f0, edge.f1, p0, p1, toward0);
            const Vec3d q1 = sides.side_centroid(edge.f1, edge.f0, p0, p1, -1.0 * toward0);
            const Vec3d m0 = normalized(cross(p1 - p0, q0 - p0)), m1 = normalized(cross(q1 - p0, p1 - p0));
            noise = length(m0) > 0 && length(m1) > 0 && !(dot(m0, m1) < cos_crease);
        }
        // f1's third vertex below f0's plane: a ridge.
        const bool ridge = dot(n0, position_of(vertices, edge.v3) - p0) < 0;
        candidates.push_back({edge.v0, edge.v1, p0, p1, ridge, noise});
        edge_of.push_back(e);
    }
    const std::vector<uint8_t> kept = select_crease_runs(candidates, min_length);
    for (size_t i = 0; i < kept.size(); ++i) per_edge[edge_of[i]] = kept[i];
    return per_edge;
}

}  // namespace inkbake
