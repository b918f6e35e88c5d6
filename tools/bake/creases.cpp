// creases.cpp — rule (b) first (it decides auto smooth's hard edges), then the render vertices,
// then rule (a) from them.
#include "creases.h"

#include "crease_candidates.h"

namespace inkbake {
namespace {

// The render vertex triangle t uses at welded vertex v.
uint32_t render_corner(const std::vector<emesh::Triangle>& triangles, const RenderVertices& render, uint32_t t,
                       uint32_t v) {
    const emesh::Triangle& tri = triangles[t];
    return render.triangles[t].v[tri.v[0] == v ? 0 : tri.v[1] == v ? 1 : 2];
}

}  // namespace

RenderVertices decide_creases(EdgeList& edges, const EdgeGroups& groups, const std::vector<emesh::Vertex>& vertices,
                              const std::vector<emesh::Triangle>& triangles, const std::vector<uint32_t>& corner_given,
                              const std::vector<Vec3f>& given, float crease_angle_deg, double min_length,
                              BakeStats& stats) {
    const std::vector<uint8_t> on_run =
        select_edge_creases(edges, groups, triangles, vertices, crease_angle_deg, min_length);
    std::vector<uint8_t> hard(edges.size());
    for (size_t e = 0; e < edges.size(); ++e) {
        stats.angle_crease_edges += (edges[e].flags & emesh::kEdgeCrease) != 0;
        stats.run_crease_edges += on_run[e];
        // Shading never smooths across an edge whose faces disagree about which side is out, nor
        // across one shared by more than two faces.
        hard[e] = on_run[e] || (edges[e].flags & (emesh::kEdgeNonManifold | emesh::kEdgeInconsistent)) != 0;
    }
    RenderVertices render = split_render_vertices(vertices, triangles, groups, hard, corner_given, given, stats);
    if (render.empty()) return render;  // a 1.0/1.1 file: CREASE stays the plain angle rule

    uint64_t creases = 0;
    for (size_t e = 0; e < edges.size(); ++e) {
        emesh::Edge& edge = edges[e];
        edge.flags &= ~uint32_t(emesh::kEdgeCrease);
        if (edge.face_count != 2) continue;  // CREASE compares f0 with f1 (none: boundary; more: non-manifold)
        const bool split = render_corner(triangles, render, edge.f0, edge.v0) != render_corner(triangles, render, edge.f1, edge.v0) ||
                           render_corner(triangles, render, edge.f0, edge.v1) != render_corner(triangles, render, edge.f1, edge.v1);
        stats.hard_normal_edges += split;
        if (split || on_run[e]) {
            edge.flags |= emesh::kEdgeCrease;
            ++creases;
        }
    }
    stats.crease_edges = creases;
    return render;
}

}  // namespace inkbake
