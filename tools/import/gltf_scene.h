// gltf_scene.h — which meshes the default scene shows, and where.
//
// The default scene is `scene`, else scene 0; a file without scenes shows every root node (a
// node that is nobody's child). The node graph is checked as a whole first: indices in range,
// no cycles, at most one parent per node, so that walking it visits each node once.
#pragma once

#include <string>
#include <vector>

#include "gltf_tinygltf.h"
#include "gltf_transform.h"
#include "polygon_soup.h"

namespace inkbake {
namespace gltf {

struct MeshInstance {
    int mesh;
    int node;
    // The node's world transform. Identity for a skinned mesh: the specification has its node
    // transform ignored (only joints move it), and in bind pose the joints' world matrices
    // cancel the inverse bind matrices, which leaves the vertices as stored.
    Mat4 world;
};

// In depth-first order of the scene's nodes.
ImportError collect_mesh_instances(const tinygltf::Model& model,
                                   std::vector<MeshInstance>& instances,
                                   std::vector<std::string>& warnings);

}  // namespace gltf
}  // namespace inkbake
