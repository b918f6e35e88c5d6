// subdivide.h — uniform subdivision of the welded polygon mesh with OpenSubdiv, before
// triangulation, so Catmull-Clark works on the input's own quads and n-gons.
#pragma once

#include <cstdint>
#include <string>

#include "baked_mesh.h"
#include "weld.h"

namespace inkbake {

// The bake refuses to subdivide beyond this many triangles: past it the pipeline's own arrays
// (a few hundred bytes per triangle across its stages) outgrow any machine we bake on.
constexpr uint64_t kMaxSubdividedTriangles = uint64_t(1) << 28;

// Triangles that `levels` levels of `scheme` make from polygons with these corner counts (as the
// bake later triangulates them: two per quad), saturating instead of overflowing.
uint64_t predicted_subdivided_triangles(const std::vector<uint32_t>& face_offsets, int levels, SubdivisionScheme scheme);

// Replaces `soup` by `options.subdivide_levels` levels of `options.scheme` applied to its welded
// polygons (loop first triangulates them). Kept sharp: boundary edges and corners (OpenSubdiv's
// boundary interpolation), the coarse mesh's creases by the bake's angle-and-run rule (see
// crease_runs.h; on the polygons' own dihedral angles, without crease_candidates.h's side planes,
// which need the triangle mesh) and non-manifold edges (infinitely sharp creases). Polygons using non-finite positions are dropped
// (counted in stats.nonfinite_faces_dropped). Given normals are dropped: they describe the coarse
// surface, not the refined one, so the bake recomputes them (stats.dropped_given_normals).
// Returns an error message (empty on success), before allocating when the result is too large.
std::string subdivide_soup(PolygonSoup& soup, const WeldResult& weld, const BakeOptions& options, BakeStats& stats);

}  // namespace inkbake
