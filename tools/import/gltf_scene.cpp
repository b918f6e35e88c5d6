// gltf_scene.cpp — node graph checks, default scene, world transforms.
#include "gltf_scene.h"

#include <cstdint>

#include "file_bytes.h"
#include "gltf_messages.h"

namespace inkbake {
namespace gltf {
namespace {

std::string node_name(size_t i) { return "node " + std::to_string(i); }

ImportError check_array_size(size_t node, const char* field, size_t size, size_t expected) {
    if (size == 0 || size == expected) return {};
    return invalid_input(node_name(node) + ": " + field + " has " + std::to_string(size) +
                         " numbers, " + std::to_string(expected) + " expected");
}

ImportError check_node_fields(const tinygltf::Model& model) {
    const size_t node_count = model.nodes.size();
    for (size_t i = 0; i < node_count; ++i) {
        const tinygltf::Node& node = model.nodes[i];
        for (int child : node.children) {
            if (child < 0 || size_t(child) >= node_count) {
                return invalid_input(node_name(i) + ": child " + std::to_string(child) +
                                     " out of range (" + counted(node_count, "node", "nodes") +
                                     ")");
            }
        }
        if (node.mesh < -1 || (node.mesh >= 0 && size_t(node.mesh) >= model.meshes.size())) {
            return invalid_input(node_name(i) + ": mesh " + std::to_string(node.mesh) +
                                 " out of range (" +
                                 counted(model.meshes.size(), "mesh", "meshes") + ")");
        }
        if (ImportError e = check_array_size(i, "matrix", node.matrix.size(), 16)) return e;
        if (ImportError e = check_array_size(i, "translation", node.translation.size(), 3)) {
            return e;
        }
        if (ImportError e = check_array_size(i, "rotation", node.rotation.size(), 4)) return e;
        if (ImportError e = check_array_size(i, "scale", node.scale.size(), 3)) return e;
    }
    return {};
}

// Depth-first over the whole graph (not just the scene: a cycle has no root to start from).
// Iterative, so a deep hierarchy cannot exhaust the stack.
ImportError check_no_cycles(const tinygltf::Model& model) {
    enum : uint8_t { unvisited, on_path, finished };
    std::vector<uint8_t> state(model.nodes.size(), unvisited);
    struct Frame {
        int node;
        size_t next_child;
    };
    std::vector<Frame> path;
    for (size_t start = 0; start < model.nodes.size(); ++start) {
        if (state[start] != unvisited) continue;
        state[start] = on_path;
        path.push_back({int(start), 0});
        while (!path.empty()) {
            const int node = path.back().node;
            const std::vector<int>& children = model.nodes[size_t(node)].children;
            if (path.back().next_child == children.size()) {
                state[size_t(node)] = finished;
                path.pop_back();
                continue;
            }
            const int child = children[path.back().next_child++];
            if (state[size_t(child)] == on_path) {
                return invalid_input(node_name(size_t(node)) + " is its own ancestor (cycle)");
            }
            if (state[size_t(child)] == unvisited) {
                state[size_t(child)] = on_path;
                path.push_back({child, 0});
            }
        }
    }
    return {};
}

// The specification allows one parent per node; with two, a walk would visit a subtree twice
// (and a chain of such nodes could multiply the work without bound).
ImportError find_parents(const tinygltf::Model& model, std::vector<int>& parent) {
    parent.assign(model.nodes.size(), -1);
    for (size_t i = 0; i < model.nodes.size(); ++i) {
        for (int child : model.nodes[i].children) {
            int& known = parent[size_t(child)];
            if (known == int(i)) {
                return invalid_input(node_name(i) + " lists child " + std::to_string(child) +
                                     " twice");
            }
            if (known != -1) {
                return invalid_input(node_name(size_t(child)) + " has two parents (nodes " +
                                     std::to_string(known) + " and " + std::to_string(i) + ")");
            }
            known = int(i);
        }
    }
    return {};
}

ImportError find_roots(const tinygltf::Model& model, const std::vector<int>& parent,
                       std::vector<int>& roots, std::string& when_empty,
                       std::vector<std::string>& warnings) {
    const size_t node_count = model.nodes.size();
    if (model.scenes.empty()) {
        if (model.defaultScene >= 0) {
            warnings.push_back("scene " + std::to_string(model.defaultScene) +
                               " does not exist (the file has no scenes): using every root node");
        }
        for (size_t i = 0; i < node_count; ++i) {
            if (parent[i] == -1) roots.push_back(int(i));
        }
        when_empty = "the file has no scenes, and its root nodes show no meshes";
        return {};
    }
    const int chosen = model.defaultScene == -1 ? 0 : model.defaultScene;
    if (chosen < 0 || size_t(chosen) >= model.scenes.size()) {
        return invalid_input("scene " + std::to_string(chosen) + " out of range (" +
                             counted(model.scenes.size(), "scene", "scenes") + ")");
    }
    const std::string scene = "scene " + std::to_string(chosen);
    std::vector<bool> listed(node_count, false);
    for (int node : model.scenes[size_t(chosen)].nodes) {
        if (node < 0 || size_t(node) >= node_count) {
            return invalid_input(scene + ": node " + std::to_string(node) + " out of range (" +
                                 counted(node_count, "node", "nodes") + ")");
        }
        if (listed[size_t(node)]) {
            return invalid_input(scene + " lists node " + std::to_string(node) + " twice");
        }
        if (parent[size_t(node)] != -1) {
            return invalid_input(scene + " lists node " + std::to_string(node) +
                                 " as a root, but it is a child of node " +
                                 std::to_string(parent[size_t(node)]));
        }
        listed[size_t(node)] = true;
        roots.push_back(node);
    }
    when_empty = scene + " shows no meshes";
    return {};
}

Mat4 local_matrix(const tinygltf::Node& node) {
    Mat4 matrix{};
    if (node.matrix.size() == 16) {
        for (int i = 0; i < 16; ++i) matrix.m[i] = node.matrix[size_t(i)];
        return matrix;
    }
    double translation[3] = {0, 0, 0}, rotation[4] = {0, 0, 0, 1}, scale[3] = {1, 1, 1};
    for (size_t i = 0; i < node.translation.size(); ++i) translation[i] = node.translation[i];
    for (size_t i = 0; i < node.rotation.size(); ++i) rotation[i] = node.rotation[i];
    for (size_t i = 0; i < node.scale.size(); ++i) scale[i] = node.scale[i];
    return compose_trs(translation, rotation, scale);
}

}  // namespace

ImportError collect_mesh_instances(const tinygltf::Model& model,
                                   std::vector<MeshInstance>& instances,
                                   std::vector<std::string>& warnings) {
    if (ImportError error = check_node_fields(model)) return error;
    if (ImportError error = check_no_cycles(model)) return error;
    std::vector<int> parent;
    if (ImportError error = find_parents(model, parent)) return error;
    std::vector<int> roots;
    std::string when_empty;
    if (ImportError error = find_roots(model, parent, roots, when_empty, warnings)) return error;

    // After the checks above this visits every node at most once.
    struct Pending {
        int node;
        Mat4 parent_world;
    };
    std::vector<Pending> pending;
    for (auto root = roots.rbegin(); root != roots.rend(); ++root) {
        pending.push_back({*root, identity_matrix()});
    }
    while (!pending.empty()) {
        const Pending next = pending.back();
        pending.pop_back();
        const tinygltf::Node& node = model.nodes[size_t(next.node)];
        const Mat4 world = multiply(next.parent_world, local_matrix(node));
        if (node.mesh >= 0) {
            instances.push_back({node.mesh, next.node, node.skin >= 0 ? identity_matrix() : world});
        }
        for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) {
            pending.push_back({*child, world});
        }
    }
    if (instances.empty()) warnings.push_back(when_empty);
    return {};
}

}  // namespace gltf
}  // namespace inkbake
