// diagonals.h — keeps triangulation from making a manifold polygon mesh non-manifold.
#pragma once

#include <vector>

#include "topology.h"

namespace inkbake {

// Two quads that share two opposite corners (a "doublet": a vertex with only two edges, common in
// subdivision-modelled meshes such as Suzanne) may both be split along the diagonal joining those
// corners, which puts four triangles on one edge. Each quad is triangulated alone, so this is
// repaired afterwards: every quad whose diagonal lies on an edge with more than two triangles,
// but the first, is re-split along its other diagonal, when that one is free and keeps both
// triangles facing the way the quad does. Collisions are rare, so the common case costs one scan
// of the groups. Returns how many quads were re-split; `groups` is rebuilt when any was.
size_t resolve_diagonal_collisions(std::vector<emesh::Triangle>& triangles, std::vector<uint8_t>& input_edge_mask,
                                   const std::vector<uint32_t>& polygon_of, const std::vector<emesh::Vertex>& vertices,
                                   EdgeGroups& groups);

}  // namespace inkbake
