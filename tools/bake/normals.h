// normals.h — one unit normal per welded vertex.
#pragma once

#include <vector>

#include "baked_mesh.h"
#include "triangulate.h"
#include "vec3d.h"

namespace inkbake {

// Each corner's share of an angle-weighted vertex normal (Thuermer & Wuethrich 1998): the
// triangle's unit normal times the corner's angle, in out[k]. Returns a bit mask of the corners
// that contribute (none for a zero-area triangle, not corner k when a side leaving it has zero
// length). The welded normals below and the corner normals of auto smooth (corner_normals.h) both
// sum these, so a smooth vertex gets the same normal from either.
unsigned angle_weighted_corners(const Vec3d p[3], Vec3d out[3]);

// Given normals win: a vertex with at least one finite given normal on a kept triangle gets the
// normalized sum of those (corners that split a vertex's normals are averaged, since the file has
// one normal per welded vertex). Other vertices get the angle-weighted sum of their triangles'
// unit normals (Thuermer & Wuethrich 1998). Given normals that are zero or not finite are
// ignored and counted in stats.unusable_given_normals. A vertex where both vanish gets +Y, counted in
// stats.fallback_normals, so no NaN ever reaches the file.
void compute_vertex_normals(std::vector<emesh::Vertex>& vertices, const std::vector<emesh::Triangle>& triangles,
                            const std::vector<SoupTriangle>& corner_normals, const std::vector<Vec3f>& given,
                            BakeStats& stats);

}  // namespace inkbake
