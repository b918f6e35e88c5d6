// orientation.h — consistent triangle winding, and outward winding for closed components.
#pragma once

#include <vector>

#include "baked_mesh.h"
#include "topology.h"

namespace inkbake {

struct OrientationResult {
    size_t components = 0;           // connected through manifold edges
    size_t inconsistent_edges = 0;   // manifold edges whose two faces disagreed, before repair
    size_t flipped = 0;              // triangles whose winding was reversed
    // Without repair: per triangle, 1 where the repair would have reversed it; empty when it
    // would reverse none (and always after a repair). What the crease rule looks through, so that
    // it compares faces oriented alike whatever windings the file keeps.
    std::vector<uint8_t> reversed;
};

// Counts inconsistently wound manifold edges and, when `repair` is set, flips triangles so that
// each component (triangles joined across edges with exactly two faces) is wound one way: the
// way most of its triangles already are, or outward (positive volume) when the component is closed.
// Flipping swaps v[1] and v[2], and the matching bits of input_edge_mask. Non-orientable parts
// (a Moebius strip) keep some inconsistent edges; build_edges flags them.
OrientationResult orient_triangles(const EdgeGroups& groups, std::vector<emesh::Triangle>& triangles,
                                   std::vector<uint8_t>& input_edge_mask,
                                   const std::vector<emesh::Vertex>& vertices, bool repair);

}  // namespace inkbake
