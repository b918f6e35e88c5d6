// Real meshes baked with the project's inkbake for the render tests; empty when inkbake or the
// source is missing (the tests then skip).
#pragma once

#include <string>

namespace inkfin_test {

// samples/spot.obj (Keenan Crane's cow, 5856 triangles), baked once per test process.
const std::string& baked_spot();
// ../shared/testdata/real/beetle.obj (boundaries and non-manifold edges), when present.
const std::string& baked_beetle();
// make_scan_sphere(true) (a sphere with scan-like bumps) baked with inkbake --simplify.
const std::string& baked_scan_sphere();

}  // namespace inkfin_test
