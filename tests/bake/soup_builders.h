// soup_builders.h — polygon soups with known answers, for the bake tests.
#pragma once

#include <vector>

#include "bake.h"

namespace bake_test {

inkbake::PolygonSoup soup(const std::vector<inkbake::Vec3f>& positions,
                          const std::vector<std::vector<uint32_t>>& polygons);

inkbake::PolygonSoup cube_quads();              // 8 positions, 6 outward quads, side 2
inkbake::PolygonSoup cube_split_faces();        // 24 positions (4 per face, glTF style), 12 triangles
inkbake::PolygonSoup tetrahedron();             // 4 positions, 4 triangles
inkbake::PolygonSoup grid(int nx, int ny);      // (nx+1)(ny+1) positions, nx*ny quads in the XY plane
inkbake::PolygonSoup uv_sphere(int rings, int segments);  // closed, poles as triangle fans
// cube_quads() with OBJ-style per-corner normals: every corner of a face names that face's normal.
inkbake::PolygonSoup cube_quads_with_face_normals();
// A closed cylinder of radius 1 from y = -1 to 1: `segments` side quads, two caps of triangles
// around a centre vertex (2 * segments + 2 positions). With normals: radial ones on the side
// corners (one per ring position), +-Y on the cap corners, as an exporter writes a hard-edged cap.
inkbake::PolygonSoup cylinder(int segments, bool with_normals);
// The outward axis direction of a triangle on cube_quads()'s surface: the axis along which its
// three corners share one coordinate, with that coordinate's sign.
inkbake::Vec3f cube_face_normal(const inkbake::BakedMesh& m, const emesh::Triangle& t);

inkbake::BakedMesh bake_ok(inkbake::PolygonSoup s, const inkbake::BakeOptions& options = {});

// Signed volume of the baked mesh (positive when wound outward).
double signed_volume(const inkbake::BakedMesh& m);

}  // namespace bake_test
