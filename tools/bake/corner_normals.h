// corner_normals.h — the normal each triangle corner is shaded with, and the render vertices
// (format 1.2's RVTX, RMAP, RTRI) those normals split the welded vertices into.
//
// The bake welds by position, which is right for topology, and VERT keeps one normal per
// welded vertex (the outline's EVOs use it). Shading needs more: a hard-surface model's flat
// faces must keep their own normals at a hard edge. So, per corner:
//
//  - A usable given normal (OBJ `vn`, glTF NORMAL on unwelded vertices, PLY/OFF vertex normals)
//    is kept, normalized.
//  - Otherwise "auto smooth": the angle-weighted sum (as the welded normals) of the face normals
//    around the corner's vertex that its face reaches without crossing a hard edge. Hard edges
//    are the ones the caller names (the crease rule, crease_runs.h; non-manifold and inconsistent
//    edges); a vertex on no hard edge is one smooth fan, even where its faces only touch there.
//
// Corners of one welded vertex whose normals agree within kSameNormalRad share a render vertex,
// whose normal is their normalized sum (in corner order, so it is deterministic); a welded vertex
// left with one render vertex keeps VERT's normal bit for bit, so a smooth region shades exactly
// as it does from VERT. Render vertices are in welded-vertex order (RMAP is non-decreasing), the
// groups of a vertex in the order of their first corner.
#pragma once

#include <cstdint>
#include <vector>

#include "baked_mesh.h"
#include "topology.h"
#include "triangulate.h"

namespace inkbake {

// Normals closer than this (radians) are one normal. Exporters write a seam's copies (UV seams,
// a glTF primitive's duplicated vertices) with identical normals, or ones a float rounding apart
// (1e-7); a hard edge anyone means is degrees. 1e-3 lies far from both.
constexpr double kSameNormalRad = 1e-3;

// Per corner (triangle * 3 + k of `triangles`), the given normal index (into the soup's normals)
// it brings, or kNoNormal. The orientation repair swaps corners and the diagonal repair re-splits
// quads, so corners are matched to the soup triangles by vertex, within their polygon. Empty when
// no soup triangle has a given normal.
std::vector<uint32_t> corner_given_normals(const std::vector<emesh::Triangle>& triangles,
                                           const std::vector<SoupTriangle>& soup_triangles);

struct RenderVertices {
    std::vector<emesh::Vertex> vertices;     // RVTX: position of VERT[map[i]], the corner normal
    std::vector<uint32_t> map;               // RMAP: the welded vertex of each
    std::vector<emesh::Triangle> triangles;  // RTRI: per triangle, the render vertex of each corner
    bool empty() const { return vertices.empty(); }
};

// The render vertices of the mesh, or none (all three empty) when every welded vertex would have
// exactly one: then VERT and TRIS already say everything. `hard_edge` has one entry per edge
// group (= per EDGE record); `corner_given` is corner_given_normals()'s result (may be empty) over
// `given`. Counts render and split vertices in `stats`.
RenderVertices split_render_vertices(const std::vector<emesh::Vertex>& vertices,
                                     const std::vector<emesh::Triangle>& triangles, const EdgeGroups& groups,
                                     const std::vector<uint8_t>& hard_edge, const std::vector<uint32_t>& corner_given,
                                     const std::vector<Vec3f>& given, BakeStats& stats);

}  // namespace inkbake
