// A test mesh written as a GLB whose one node is animated (no skin: the mesh rides its node,
// which format 1.4 binds rigidly), for the runtime's checks that lines stay on the posed surface.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "test_meshes.h"

namespace inkfin_test {

struct NodeKey {
    float time;
    std::array<float, 3> translation;
    std::array<float, 4> rotation;  // x, y, z, w
};

// `mesh` on node 0, its clip "move" (LINEAR) through `keys`.
void write_animated_glb(const std::string& path, const TestMesh& mesh, const std::vector<NodeKey>& keys);

}  // namespace inkfin_test
