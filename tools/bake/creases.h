// creases.h — the bake's one crease concept: which edges are creases, and the render vertices
// that follow from them.
//
// An edge (with two faces) is a crease when
//  (a) its two faces' corners at the edge use different render vertices (a hard normal edge:
//      given normals that differ there, or an auto smooth split), or
//  (b) its dihedral angle exceeds --crease-angle, on its faces and on side planes a little away
//      from it (crease_candidates.h), and it lies on a run of such edges at least
//      --crease-min-run model radii long (crease_runs.h).
// Rule (b) also decides the hard edges of auto smooth (corner_normals.h), with non-manifold
// and inconsistently wound edges, so shading and lines agree.
#pragma once

#include <cstdint>
#include <vector>

#include "baked_mesh.h"
#include "corner_normals.h"
#include "topology.h"

namespace inkbake {

// Decides the creases of the baked mesh: computes its render vertices (none for a smooth mesh)
// and, when there are any, rewrites the edges' kEdgeCrease flags by rules (a) and (b). Without
// render vertices the file is a 1.0 or 1.1 file, whose CREASE means the plain angle rule, so the
// flags are left as build_edges set them (the writer stamps 1.2 only on files with the render
// sections), unless `later_minor`: the file holds a section of 1.2 or later anyway (SNRM, 1.3), so
// its CREASE is read as the bake's decision and gets rule (a).
//
// `edges` come from build_edges (kEdgeCrease: the plain angle rule) over `groups`; `reversed` is
// OrientationResult::reversed (the rule looks at the faces wound alike, so a file that keeps
// disagreeing windings gets the creases and normals of the repaired one); `input_edge_mask`,
// `soup_triangles` and `given` are the triangulation's and the soup's, for the corners' given
// normals. `min_length` is crease_min_run times the model's radius. Fills the crease and render
// counts of `stats`.
RenderVertices decide_creases(EdgeList& edges, const EdgeGroups& groups, const std::vector<emesh::Vertex>& vertices,
                              const std::vector<emesh::Triangle>& triangles, const std::vector<uint8_t>& reversed,
                              const std::vector<uint8_t>& input_edge_mask,
                              const std::vector<SoupTriangle>& soup_triangles, const std::vector<Vec3f>& given,
                              float crease_angle_deg, double min_length, bool later_minor, BakeStats& stats);

}  // namespace inkbake
