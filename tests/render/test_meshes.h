// Small meshes made in code for the render tests, written as .emesh with the format library
// (no inkbake needed): their images are known from geometry alone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emesh.h"

namespace inkfin_test {

struct TestMesh {
    std::vector<emesh::Vertex> vertices;
    std::vector<emesh::Triangle> triangles;  // counter-clockwise seen from outside
};

// The unit sphere about the origin: `segments` around the Y axis, `rings` from pole to pole;
// normals are the positions.
TestMesh make_uv_sphere(int segments, int rings);
// The unit icosphere: the icosahedron with every triangle split into four `levels` times and
// the new vertices pushed out to the sphere (levels 2: 162 vertices, 320 triangles); normals are
// the positions.
TestMesh make_icosphere(int levels);
// The cube [-1, 1]^3, 8 shared corners, 12 triangles; normals point out of the corners.
TestMesh make_cube();
// make_cube() plus a cube half its size centered at (0, 0, -3): seen from +Z it lies wholly
// behind the first, so none of its edges may show.
TestMesh make_cube_hiding_a_cube();

// The whole .emesh file: vertices, triangles, unique edges with their topology, and EVOs built
// the way format/emesh.h describes (boundary edges get v3 = v2).
std::vector<uint8_t> to_emesh_bytes(const TestMesh& mesh);
// Writes to_emesh_bytes() to `path`; throws std::runtime_error on failure.
void write_emesh(const std::string& path, const TestMesh& mesh);
// The meshes as one OBJ model (positions and faces; inkbake makes the normals), for tests that
// need inkbake's own sections (FELD, SEED); throws std::runtime_error on failure.
void write_obj(const std::string& path, const std::vector<TestMesh>& parts);

}  // namespace inkfin_test
