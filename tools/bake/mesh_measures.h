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

// Each vertex's lumped mass (the sum of its corners' mixed areas, from mixed_corner_areas) for
// `vertex_count` vertices, and the surface's total area: the mass matrix of the heat step and of
// the direction field's shift.
struct VertexMasses {
    std::vector<double> mass;
    double total_area = 0;
};
VertexMasses lumped_masses(const std::vector<std::array<double, 3>>& corner_areas,
                           const std::vector<emesh::Triangle>& triangles, size_t vertex_count);

// Cotangent of each triangle's angle at each corner; 0 for a zero-area triangle, whose angles
// carry no information.
std::vector<std::array<double, 3>> corner_cotangents(const std::vector<emesh::Vertex>& vertices,
                                                     const std::vector<emesh::Triangle>& triangles);

}  // namespace inkbake
