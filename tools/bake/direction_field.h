// direction_field.h — a smooth n-direction field aligned to principal curvature (Knöppel,
// Crane, Pinkall, Schröder 2013, "Globally Optimal Direction Fields").
#pragma once

#include <cstdint>
#include <vector>

#include "curvature.h"
#include "emesh.h"

namespace inkbake {

struct DirectionFieldOptions {
    int symmetry = 2;        // n: 2 a line field, 4 a cross field
    double smoothing = 0.1;  // smoothing length as a fraction of sqrt(total area)
};

struct DirectionField {
    std::vector<Vec3d> directions;  // unit, tangent to each vertex normal
    uint64_t undirected = 0;        // vertices the solve left at zero (given their k1 direction)
};

// Each vertex holds u_i = r_i e^{i n phi_i} in its tangent frame. With the connection Laplacian A
// (cotan weights, transport between neighbouring frames by the rotation that takes one normal to
// the other) and the lumped mass matrix M (mixed Voronoi areas), the field solves
//     (A + M / l^2) u = M q,      q_i = |k1 - k2| e^{i n theta_i},
// theta_i the angle of the k1 direction: the curvature-aligned problem of the paper's section
// 5.2 with a positive shift. Where curvature is strongly anisotropic q dominates and u follows
// it; where it is umbilic or flat q vanishes and u is the smooth (screened harmonic) continuation
// of its surroundings over the length l. The result is one of the n directions of arg(u_i) / n;
// for n = 4 the one nearest the k1 direction.
DirectionField smooth_direction_field(const std::vector<emesh::Vertex>& vertices,
                                      const std::vector<emesh::Triangle>& triangles,
                                      const std::vector<PrincipalCurvature>& curvature,
                                      const DirectionFieldOptions& options);

}  // namespace inkbake
