// test_meshes_obj.h — meshes as OBJ text, for tests and benchmarks that run the real programs.
#pragma once

#include <string>

namespace inkfin_test {

// A closed cube of six outward quads, side 2 centred on the origin: 8 vertices, 12 triangles,
// 18 edges once baked.
extern const char* const kCubeObj;

// A torus (major radius 1, minor 0.35) of nu x nv quads written as 2 * nu * nv triangles;
// 250 x 200 gives the 100,000 triangles the bake benchmark and the kill test use.
void write_torus_obj(const std::string& path, int nu = 250, int nv = 200);

}  // namespace inkfin_test
