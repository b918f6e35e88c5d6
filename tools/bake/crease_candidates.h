// crease_candidates.h — rule (b) of the creases (creases.h) on the bake's edge records: which
// edges bend by more than the crease angle, also when judged a little away from the edge, and of
// those, which lie on long runs (crease_runs.h).
//
// build_edges flags an edge kEdgeCrease when its two faces' normals differ by more than the crease
// angle. On sliver triangles (a UV sphere's poles, the thin strips of a scan) that angle is mostly
// noise: a jitter of a tenth of a face's width tilts the face by six degrees, of its width by 45.
// So each side of a candidate is judged again on a side plane: the plane through the edge and
// the area-weighted centroid of the faces on that side within one edge length of the edge,
// reached without crossing another candidate (at most kMaxSideFaces of them). Noise averages out
// over the slivers; a face wider than the edge is its own side plane, and coplanar neighbours lie
// in it, so a CAD model's dihedrals, and any coarse mesh's, stay what they are.
#pragma once

#include <cstdint>
#include <vector>

#include "baked_mesh.h"
#include "topology.h"

namespace inkbake {

// The most faces a side plane is fitted to: enough for the slivers within an edge length of any
// edge but a fan's hub, and a bound on the work per candidate.
constexpr size_t kMaxSideFaces = 64;

// Per edge, 1 when it is a crease by rule (b): build_edges flagged it kEdgeCrease, its side planes
// also meet at more than `crease_angle_deg` (inconsistently wound edges, whose sides disagree
// about which way is out, are taken on their faces' angle alone), and it lies on a run at least
// `min_length` long. min_length <= 0 is the plain angle rule: every flagged edge, no side planes.
// `groups` are the groups the edges were built from.
std::vector<uint8_t> select_edge_creases(const EdgeList& edges, const EdgeGroups& groups,
                                         const std::vector<emesh::Triangle>& triangles,
                                         const std::vector<emesh::Vertex>& vertices, float crease_angle_deg,
                                         double min_length);

}  // namespace inkbake
