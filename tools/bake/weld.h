// weld.h — welding positions, so that seams in normals or UVs never become false boundaries.
#pragma once

#include <cstdint>
#include <vector>

#include "polygon_soup.h"

namespace inkbake {

struct WeldResult {
    std::vector<uint32_t> remap;     // input position -> welded id (kNoNormal-free: every input maps)
    std::vector<Vec3f> positions;    // one per welded id, the first input position that made it
};

// epsilon == 0: positions weld when their coordinates are equal (-0 == +0); expected O(n).
// epsilon > 0: a position welds to the first earlier representative within `epsilon` (Euclidean),
// found through a uniform grid of cell size epsilon; order-dependent but deterministic.
// Non-finite positions never weld with anything (each keeps its own id).
WeldResult weld_positions(const std::vector<Vec3f>& positions, float epsilon);

}  // namespace inkbake
