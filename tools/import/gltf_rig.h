// gltf_rig.h — a glTF file's skins, node hierarchy, morph targets and animations as format 1.4's
// rig (soup_animation.h), and how each mesh instance of the default scene is bound to it.
//
// glTF 2.0's rules: a skinned mesh's own node transform is ignored (its joints' global
// transforms times their inverse bind matrices place it); an unskinned mesh is bound rigidly to
// its own node (a joint of its own with the identity inverse bind matrix); morph targets' default
// weights are the node's `weights`, else the mesh's, else 0. Bad animation data drops what it
// touches with a warning naming it (a channel, a sampler); bad skin or node data is an error.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gltf_geometry.h"
#include "gltf_scene.h"
#include "gltf_tinygltf.h"
#include "soup_animation.h"

namespace inkbake {
namespace gltf {

// Whether the file has anything the rig keeps: skins, morph targets on a shown mesh, or
// animations. A file without is imported exactly as before the rig existed.
bool has_animation(const tinygltf::Model& model, const std::vector<MeshInstance>& instances);

struct InstanceBinding {
    bool skinned = false;
    uint32_t joint_base = 0;   // skinned: its skin's first joint in the rig; else its own joint
    uint32_t joint_count = 0;  // skinned: its skin's joint count
    uint32_t rig_node = 0;     // its node in the rig
    uint32_t zero_sum_joint = emesh::kNoIndex;  // made when a vertex's weights sum to 0
    uint32_t first_target = emesh::kNoIndex, target_count = 0;
    std::vector<double> default_weights;  // per target
    Mat4 node_rest_global;     // its node's global rest transform
};

// Builds the rig for the instances (collect_mesh_instances' list; meshes decoded with their
// animation attributes) and one binding per instance.
ImportError build_rig(const tinygltf::Model& model, const std::vector<MeshInstance>& instances,
                      const std::vector<MeshGeometry>& meshes, SoupAnimation& rig,
                      std::vector<InstanceBinding>& bindings, std::vector<std::string>& warnings);

// Appends one instance to the soup posed at rest (SPEC's formula with the rest transforms and
// default weights), with its per-position animation data. Joint indices past the skin and
// weights that are not finite or negative are errors naming the primitive and the vertex.
ImportError append_posed_instance(const MeshGeometry& mesh, InstanceBinding& binding, int mesh_index,
                                  SoupAnimation& rig, PolygonSoup& soup);

}  // namespace gltf
}  // namespace inkbake
