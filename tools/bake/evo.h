// evo.h — McGuire & Hughes' Edge Vertex Objects, one per edge, ready to upload as they are.
#pragma once

#include <vector>

#include "emesh.h"

namespace inkbake {

// v0, v1, v2, v3 positions and n0, n1 normals of each edge. Always-draw edges (boundary,
// non-manifold) repeat v2 as v3: the second face is then the first reversed, so exactly one of
// them faces the camera and the fin shader draws the edge from every side.
std::vector<emesh::Evo> build_evos(const std::vector<emesh::Edge>& edges, const std::vector<emesh::Vertex>& vertices);

}  // namespace inkbake
