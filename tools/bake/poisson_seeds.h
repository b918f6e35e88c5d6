// poisson_seeds.h — blue-noise seed points for marks, by sample elimination (Yuksel 2015).
#pragma once

#include <cstdint>
#include <vector>

#include "emesh.h"

namespace inkbake {

struct SeedPlacement {
    std::vector<emesh::Seed> seeds;
    double max_radius = 0;    // Yuksel's r_max = sqrt(area / (2 sqrt(3) count)): the spacing of
                              // `count` points in a perfect hexagonal packing of the area
    double min_distance = 0;  // the smallest 3D distance between two kept seeds, as measured
};

// Exactly `count` seeds (none when the surface has no area). 5 * count candidates are drawn
// uniformly by area from a fixed-seed PRNG; the candidate with the most close neighbours
// (Yuksel's weight sum of (1 - d / 2 r_max)^8 over 3D distances d < 2 r_max) is removed until
// `count` remain. Deterministic: same mesh and count, same bytes. Ids follow the candidates'
// draw order; each phase is a hash of the id.
SeedPlacement place_seeds(const std::vector<emesh::Vertex>& vertices, const std::vector<emesh::Triangle>& triangles,
                          uint32_t count);

}  // namespace inkbake
