// baked_mesh.h — the bake pipeline's data: options in, a mesh ready to write out.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emesh.h"
#include "polygon_soup.h"

namespace inkbake {

enum class UpAxis { y, z };

struct BakeOptions {
    float weld_epsilon = 0.0f;       // 0: weld bit-identical positions only (-0 equals +0)
    UpAxis up = UpAxis::y;           // z: the input is Z-up and is turned to inkfin's Y-up
    float crease_angle_deg = 40.0f;  // edges whose dihedral angle exceeds this get kEdgeCrease
    bool fix_orientation = true;     // make triangle winding consistent (and outward when closed)
};

// What the bake found and did, for -v, the metadata block and tests.
struct BakeStats {
    uint64_t input_positions = 0, input_polygons = 0;
    uint64_t welded_positions = 0;          // distinct positions after welding (used or not)
    uint64_t degenerate_dropped = 0;        // triangles that repeat a welded vertex
    uint64_t nonfinite_positions = 0;       // positions with NaN/inf, dropped with their faces
    uint64_t nonfinite_faces_dropped = 0;
    uint64_t given_normals_used = 0, computed_normals = 0, fallback_normals = 0;
    uint64_t unusable_given_normals = 0;    // corners whose given normal is zero, NaN or infinite
    uint64_t boundary_edges = 0, nonmanifold_edges = 0, crease_edges = 0, diagonal_edges = 0;
    uint64_t inconsistent_edges_found = 0;  // before orientation repair
    uint64_t inconsistent_edges = 0;        // after (non-orientable parts keep some)
    uint64_t flipped_triangles = 0;
    uint64_t resplit_quads = 0;             // quads re-split so their diagonals do not collide
    uint64_t components = 0;
};

struct BakedMesh {
    std::vector<emesh::Vertex> vertices;
    std::vector<emesh::Triangle> triangles;
    std::vector<emesh::Edge> edges;
    std::vector<emesh::Evo> evos;
    BakeStats stats;
    std::vector<std::string> warnings;
};

}  // namespace inkbake
