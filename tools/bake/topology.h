// topology.h — unique undirected edges of a triangle list, in linear time.
#pragma once

#include <cstdint>
#include <vector>

#include "baked_mesh.h"
#include "triangulate.h"

namespace inkbake {

// Triangle sides grouped by undirected edge. Group g holds the sides
// sides[offsets[g] .. offsets[g+1]), each encoded as triangle * 3 + k for the side
// v[k] -> v[(k+1)%3], in increasing triangle order. Groups are ordered by (min vertex, max vertex),
// so the result depends only on the triangles, never on hashing.
struct EdgeGroups {
    std::vector<uint32_t> offsets;
    std::vector<uint32_t> sides;
    // Per side (triangle * 3 + k): the other side of its edge when exactly two share it (a
    // manifold edge), else kNoIndex. What the orientation walk needs, without a group look-up.
    std::vector<uint32_t> twin;
    size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
};

EdgeGroups group_edges(const std::vector<emesh::Triangle>& triangles, size_t vertex_count);

// The EDGE records: endpoints in the direction the first face traverses them, opposite
// vertices, faces, flags (boundary, non-manifold, crease, diagonal, inconsistent, always-draw).
// `input_edge_mask` holds each triangle's SoupTriangle::input_edge_mask.
EdgeList build_edges(const EdgeGroups& groups, const std::vector<emesh::Triangle>& triangles,
                     const std::vector<uint8_t>& input_edge_mask, const std::vector<emesh::Vertex>& vertices,
                     float crease_angle_deg, BakeStats& stats);

}  // namespace inkbake
