// mesh_measures.h — per-triangle measures shared by curvature and the direction field.
#pragma once

#include <array>
#include <vector>

#include "emesh.h"

namespace inkbake {

// Meyer et al. 2003's mixed Voronoi area of each corner of each triangle: the part of the
// triangle closer to that corner for non-obtuse triangles, and the half / quarter split for
// obtuse ones, so the corner areas tile the surface exactly (they sum to the total area).
std::vector<std::array<double, 3>> mixed_corner_areas(const std::vector<emesh::Vertex>& vertices,
                                                      const std::vector<emesh::Triangle>& triangles);

// Cotangent of each triangle's angle at each corner; 0 for a zero-area triangle, whose angles
// carry no information.
std::vector<std::array<double, 3>> corner_cotangents(const std::vector<emesh::Vertex>& vertices,
                                                     const std::vector<emesh::Triangle>& triangles);

}  // namespace inkbake
