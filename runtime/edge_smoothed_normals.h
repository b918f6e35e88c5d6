// The outline's view of SNRM: per edge, per level, the smoothed normals of its two ends averaged,
// so a fin can ask where the smoothed surface faces (fin_rule.glsl's silhouette_dropped)
// without reaching for vertices it does not have.
#pragma once

#include <cstdint>
#include <vector>

#include "emesh.h"

namespace inkfin {

// smoothed_levels() levels of EDGE.count encode_octahedral() words, level by level (SNRM's
// layout with edges for vertices). A welded vertex's smoothed normal is the normalized sum of
// its render vertices' (one per side of a hard edge); an edge's, the normalized sum of its ends'.
// Empty when the file has no SNRM.
std::vector<uint32_t> edge_smoothed_normals(const emesh::View& view);

}  // namespace inkfin
