// evo.h — McGuire & Hughes' Edge Vertex Objects, one per edge, ready to upload as they are.
//
// The EVOs are the file's biggest section (72 bytes an edge, 60% of a plain bake) and are pure
// gathers from the edges and vertices, so the bake never holds them: the writer asks for them a
// few MiB at a time (write_evos) while it writes the file.
#pragma once

#include <cstddef>
#include <vector>

#include "baked_mesh.h"

namespace inkbake {

// v0, v1, v2, v3 positions and n0, n1 normals of edges [first, first + count), into out[0..count).
// Always-draw edges (boundary, non-manifold) repeat v2 as v3: the second face is then the first
// reversed, so exactly one of them faces the camera and the fin shader draws the edge from every
// side.
void write_evos(const EdgeList& edges, const std::vector<emesh::Vertex>& vertices, size_t first,
                size_t count, emesh::Evo* out);

// Every EVO at once (for tests and tools that want the section in memory).
std::vector<emesh::Evo> build_evos(const EdgeList& edges, const std::vector<emesh::Vertex>& vertices);

}  // namespace inkbake
