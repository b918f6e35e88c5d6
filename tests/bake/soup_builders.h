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

inkbake::BakedMesh bake_ok(inkbake::PolygonSoup s, const inkbake::BakeOptions& options = {});

// Signed volume of the baked mesh (positive when wound outward).
double signed_volume(const inkbake::BakedMesh& m);

}  // namespace bake_test
