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

// decide_creases() on triangles that are wound alike wherever the surface is orientable.
RenderVertices decide_on_oriented(EdgeList& edges, const EdgeGroups& groups, const std::vector<emesh::Vertex>& vertices,
                                  const std::vector<emesh::Triangle>& triangles, const std::vector<uint32_t>& corner_given,
                                  const std::vector<Vec3f>& given, float crease_angle_deg, double min_length,
                                  bool later_minor, BakeStats& stats) {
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
    if (render.empty() && !later_minor) return render;  // a 1.0/1.1 file: CREASE stays the plain angle rule

    uint64_t creases = 0;
    for (size_t e = 0; e < edges.size(); ++e) {
        emesh::Edge& edge = edges[e];
        edge.flags &= ~uint32_t(emesh::kEdgeCrease);
        if (edge.face_count != 2) continue;  // CREASE compares f0 with f1 (none: boundary; more: non-manifold)
        auto differ_at = [&](uint32_t v) {
            return !render.empty() && render_corner(triangles, render, edge.f0, v) != render_corner(triangles, render, edge.f1, v);
        };
        const bool split = differ_at(edge.v0) || differ_at(edge.v1);
        stats.hard_normal_edges += split;
        if (split || on_run[e]) {
            edge.flags |= emesh::kEdgeCrease;
            ++creases;
        }
    }
    stats.crease_edges = creases;
    return render;
}

}  // namespace

RenderVertices decide_creases(EdgeList& edges, const EdgeGroups& groups, const std::vector<emesh::Vertex>& vertices,
                              const std::vector<emesh::Triangle>& triangles, const std::vector<uint8_t>& reversed,
                              const std::vector<uint8_t>& input_edge_mask,
                              const std::vector<SoupTriangle>& soup_triangles, const std::vector<Vec3f>& given,
                              float crease_angle_deg, double min_length, bool later_minor, BakeStats& stats) {
    if (reversed.empty())
        return decide_on_oriented(edges, groups, vertices, triangles, corner_given_normals(triangles, soup_triangles),
                                  given, crease_angle_deg, min_length, later_minor, stats);
    // --keep-orientation with windings that disagree: decide on a copy wound alike (the repair's),
    // so that ridges are ridges and smooth regions smooth whatever the file keeps, then carry the
    // result back to the file's own windings.
    std::vector<emesh::Triangle> oriented = triangles;
    std::vector<uint8_t> oriented_mask = input_edge_mask;
    for (size_t t = 0; t < oriented.size(); ++t)
        if (reversed[t]) {
            std::swap(oriented[t].v[1], oriented[t].v[2]);
            const uint8_t m = oriented_mask[t];  // as orient_triangles swaps it
            oriented_mask[t] = uint8_t((m & 2) | ((m & 1) << 2) | ((m & 4) >> 2));
        }
    const EdgeGroups oriented_groups = group_edges(oriented, vertices.size());
    BakeStats unused;  // the file's edge counts are the file's edges'
    EdgeList oriented_edges =
        build_edges(oriented_groups, oriented, oriented_mask, vertices, crease_angle_deg, unused);
    RenderVertices render =
        decide_on_oriented(oriented_edges, oriented_groups, vertices, oriented,
                           corner_given_normals(oriented, soup_triangles), given, crease_angle_deg, min_length,
                           later_minor, stats);
    if (render.empty() && !later_minor) return render;
    // Both edge lists are sorted by their vertex pairs: edge e is the same edge in both.
    for (size_t e = 0; e < edges.size(); ++e)
        edges[e].flags = (edges[e].flags & ~uint32_t(emesh::kEdgeCrease)) | (oriented_edges[e].flags & emesh::kEdgeCrease);
    for (size_t t = 0; t < render.triangles.size(); ++t)
        if (reversed[t]) std::swap(render.triangles[t].v[1], render.triangles[t].v[2]);
    return render;
}

}  // namespace inkbake
