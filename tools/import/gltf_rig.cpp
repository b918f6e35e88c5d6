// gltf_rig.cpp — skins, nodes, morph targets and animations into format 1.4's rig.
#include "gltf_rig.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "file_bytes.h"
#include "gltf_accessor.h"

namespace inkbake {
namespace gltf {
namespace {

std::string node_text(int node) { return "node " + std::to_string(node); }

std::array<double, 16> to_array(const Mat4& m) {
    std::array<double, 16> a;
    std::copy(m.m, m.m + 16, a.begin());
    return a;
}

// A node's rest T, R, S; a matrix is decomposed, and refused when it is not T * R * S within 1e-5.
ImportError rest_trs(const tinygltf::Node& node, int index, emesh::Node& out, Mat4& local) {
    double t[3] = {0, 0, 0}, r[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1};
    if (node.matrix.size() == 16) {
        for (int i = 0; i < 16; ++i) local.m[i] = node.matrix[size_t(i)];
        for (int a = 0; a < 3; ++a) t[a] = local.m[12 + a];
        double col[3][3];
        for (int c = 0; c < 3; ++c) {
            s[c] = std::sqrt(local.m[c * 4] * local.m[c * 4] + local.m[c * 4 + 1] * local.m[c * 4 + 1] +
                             local.m[c * 4 + 2] * local.m[c * 4 + 2]);
            for (int row = 0; row < 3; ++row) col[c][row] = s[c] > 0 ? local.m[c * 4 + row] / s[c] : 0;
        }
        if (linear_determinant(local) < 0) {  // a mirror: a negative scale on x
            s[0] = -s[0];
            for (int row = 0; row < 3; ++row) col[0][row] = -col[0][row];
        }
        // The quaternion of the rotation matrix with columns col (Shepperd's method).
        const double m00 = col[0][0], m11 = col[1][1], m22 = col[2][2], trace = m00 + m11 + m22;
        auto e = [&](int row, int c) { return col[c][row]; };
        if (trace > 0) {
            const double k = 0.5 / std::sqrt(trace + 1);
            r[3] = 0.25 / k, r[0] = (e(2, 1) - e(1, 2)) * k, r[1] = (e(0, 2) - e(2, 0)) * k, r[2] = (e(1, 0) - e(0, 1)) * k;
        } else if (m00 > m11 && m00 > m22) {
            const double k = 2 * std::sqrt(1 + m00 - m11 - m22);
            r[3] = (e(2, 1) - e(1, 2)) / k, r[0] = 0.25 * k, r[1] = (e(0, 1) + e(1, 0)) / k, r[2] = (e(0, 2) + e(2, 0)) / k;
        } else if (m11 > m22) {
            const double k = 2 * std::sqrt(1 + m11 - m00 - m22);
            r[3] = (e(0, 2) - e(2, 0)) / k, r[0] = (e(0, 1) + e(1, 0)) / k, r[1] = 0.25 * k, r[2] = (e(1, 2) + e(2, 1)) / k;
        } else {
            const double k = 2 * std::sqrt(1 + m22 - m00 - m11);
            r[3] = (e(1, 0) - e(0, 1)) / k, r[0] = (e(0, 2) + e(2, 0)) / k, r[1] = (e(1, 2) + e(2, 1)) / k, r[2] = 0.25 * k;
        }
        const Mat4 back = compose_trs(t, r, s);
        double largest = 1, off = 0;
        for (int i = 0; i < 16; ++i) largest = std::max(largest, std::fabs(local.m[i])), off = std::max(off, std::fabs(back.m[i] - local.m[i]));
        if (!(off <= 1e-5 * largest))
            return invalid_input(node_text(index) + ": its matrix is not a translation, rotation and scale (T * R * S), which an animated file needs");
    } else {
        for (size_t i = 0; i < node.translation.size(); ++i) t[i] = node.translation[i];
        for (size_t i = 0; i < node.rotation.size(); ++i) r[i] = node.rotation[i];
        for (size_t i = 0; i < node.scale.size(); ++i) s[i] = node.scale[i];
        local = compose_trs(t, r, s);
    }
    const double len = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    if (!(len > 0) || !std::isfinite(len)) r[0] = r[1] = r[2] = 0, r[3] = 1;
    else for (double& q : r) q /= len;
    for (int a = 0; a < 3; ++a) out.translation[a] = narrow_to_float(t[a]), out.scale[a] = narrow_to_float(s[a]);
    for (int a = 0; a < 4; ++a) out.rotation[a] = float(r[a]);
    out.reserved = 0;
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(out.translation[a]) || !std::isfinite(out.scale[a]))
            return invalid_input(node_text(index) + ": its rest transform is not finite");
    return {};
}

// The glTF node each node's parent is (-1: a root); collect_mesh_instances checked the graph.
std::vector<int> parents_of(const tinygltf::Model& model) {
    std::vector<int> parent(model.nodes.size(), -1);
    for (size_t i = 0; i < model.nodes.size(); ++i)
        for (int child : model.nodes[i].children) parent[size_t(child)] = int(i);
    return parent;
}

struct Sampled {
    emesh::Sampler sampler;
    std::vector<float> floats;  // times, then values
};

// One channel's sampler read and checked; an empty string on success, else why it is dropped.
std::string read_sampler(const tinygltf::Model& model, const tinygltf::AnimationSampler& in, uint32_t components,
                         bool rotation, const std::string& where, Sampled& out) {
    std::vector<float> times, values;
    if (ImportError e = read_element_floats(model, in.input, where + " input", TINYGLTF_TYPE_SCALAR, times)) return e.message;
    const int type = components == 3 ? TINYGLTF_TYPE_VEC3 : components == 4 && rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_SCALAR;
    if (ImportError e = read_element_floats(model, in.output, where + " output", type, values)) return e.message;
    uint32_t interpolation;
    if (in.interpolation == "STEP") interpolation = uint32_t(emesh::Interpolation::step);
    else if (in.interpolation == "LINEAR" || in.interpolation.empty()) interpolation = uint32_t(emesh::Interpolation::linear);
    else if (in.interpolation == "CUBICSPLINE") interpolation = uint32_t(emesh::Interpolation::cubic_spline);
    else return "interpolation \"" + in.interpolation + "\" is not STEP, LINEAR or CUBICSPLINE";
    const bool cubic = interpolation == uint32_t(emesh::Interpolation::cubic_spline);
    const size_t n = times.size(), expected = n * components * (cubic ? 3 : 1);
    if (n == 0) return "it has no keys";
    if (n > UINT32_MAX / 4) return "it has too many keys";
    if (values.size() != expected)
        return std::to_string(n) + " times and " + std::to_string(values.size()) + " output floats, " + std::to_string(expected) + " expected";
    for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(times[i])) return "key " + std::to_string(i) + " has a time that is not finite";
        if (times[i] < 0) return "key " + std::to_string(i) + " has a negative time";
        if (i && !(times[i] > times[i - 1])) return "its times do not increase at key " + std::to_string(i);
    }
    for (size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i])) return "output float " + std::to_string(i) + " is not finite";
    if (rotation)  // the keys' values normalized (a consumer would), the cubic tangents as given
        for (size_t i = 0; i < n; ++i) {
            float* q = values.data() + (cubic ? 12 * i + 4 : 4 * i);
            const double len = std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] + double(q[3]) * q[3]);
            if (!(len > 0)) return "key " + std::to_string(i) + " is a zero rotation";
            for (int c = 0; c < 4; ++c) q[c] = float(q[c] / len);
        }
    out.sampler = {interpolation, uint32_t(n), 0, components};
    out.floats = std::move(times);
    out.floats.insert(out.floats.end(), values.begin(), values.end());
    return {};
}

void add_clips(const tinygltf::Model& model, const std::vector<uint32_t>& node_map, const std::vector<InstanceBinding>& bindings,
               const std::vector<int>& binding_of_node, SoupAnimation& rig, std::vector<std::string>& warnings) {
    size_t unmoving = 0;
    for (size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& anim = model.animations[a];
        const std::string name = anim.name.empty() ? "clip " + std::to_string(a) : anim.name;
        emesh::Clip clip{uint32_t(rig.channels.size()), 0, 0.0f, 0};
        std::set<std::pair<uint32_t, uint32_t>> seen;
        for (size_t c = 0; c < anim.channels.size(); ++c) {
            const tinygltf::AnimationChannel& ch = anim.channels[c];
            const std::string where = "animation \"" + name + "\" channel " + std::to_string(c);
            auto drop = [&](const std::string& why) { warnings.push_back(where + " dropped: " + why); };
            if (ch.target_node < 0 || size_t(ch.target_node) >= model.nodes.size()) {
                drop("it names node " + std::to_string(ch.target_node) + ", which does not exist");
                continue;
            }
            if (ch.sampler < 0 || size_t(ch.sampler) >= anim.samplers.size()) {
                drop("it names sampler " + std::to_string(ch.sampler) + ", which does not exist");
                continue;
            }
            const std::string& p = ch.target_path;
            const uint32_t path = p == "translation" ? 0 : p == "rotation" ? 1 : p == "scale" ? 2 : p == "weights" ? 3 : 4;
            if (path == 4) {
                drop("path \"" + p + "\" is not translation, rotation, scale or weights");
                continue;
            }
            const uint32_t node = node_map[size_t(ch.target_node)];
            if (node == emesh::kNoIndex) {
                ++unmoving;  // a node that moves no mesh: nothing to keep
                continue;
            }
            uint32_t components = path == 1 ? 4 : 3;
            if (path == 3) {
                const int b = binding_of_node[size_t(ch.target_node)];
                components = b < 0 ? 0 : bindings[size_t(b)].target_count;
                if (!components) {
                    drop(node_text(ch.target_node) + " shows no mesh with morph targets");
                    continue;
                }
            }
            if (!seen.insert({node, path}).second) {
                drop("another channel of the clip animates " + node_text(ch.target_node) + "'s " + p);
                continue;
            }
            Sampled sampled;
            const std::string why = read_sampler(model, anim.samplers[size_t(ch.sampler)], components, path == 1,
                                                 where + " sampler " + std::to_string(ch.sampler), sampled);
            if (!why.empty()) {
                drop(why);
                continue;
            }
            if (rig.keys.size() + sampled.floats.size() > UINT32_MAX) {
                drop("the clips hold more key data than 32-bit indices reach");
                continue;
            }
            sampled.sampler.first_float = uint32_t(rig.keys.size());
            clip.duration = std::max(clip.duration, sampled.floats[sampled.sampler.key_count - 1]);
            rig.keys.insert(rig.keys.end(), sampled.floats.begin(), sampled.floats.end());
            rig.channels.push_back({node, path, uint32_t(rig.samplers.size()), 0});
            rig.samplers.push_back(sampled.sampler);
            ++clip.channel_count;
        }
        rig.clips.push_back(clip);
        rig.clip_names.push_back(name);
    }
    if (unmoving)
        warnings.push_back("dropped " + std::to_string(unmoving) + (unmoving == 1 ? " animation channel" : " animation channels") +
                           " of nodes that move no mesh");
}

}  // namespace

bool has_animation(const tinygltf::Model& model, const std::vector<MeshInstance>& instances) {
    if (!model.skins.empty() || !model.animations.empty()) return true;
    for (const MeshInstance& instance : instances)
        for (const tinygltf::Primitive& p : model.meshes[size_t(instance.mesh)].primitives)
            if (!p.targets.empty()) return true;
    return false;
}

ImportError build_rig(const tinygltf::Model& model, const std::vector<MeshInstance>& instances,
                      const std::vector<MeshGeometry>& meshes, SoupAnimation& rig,
                      std::vector<InstanceBinding>& bindings, std::vector<std::string>& warnings) {
    const size_t node_count = model.nodes.size();
    const std::vector<int> parent = parents_of(model);
    // Which nodes the rig needs: the instances' nodes, the joints of their skins, and every
    // ancestor of those.
    std::vector<uint8_t> needed(node_count, 0);
    std::vector<int> skins_used;
    for (const MeshInstance& instance : instances) {
        needed[size_t(instance.node)] = 1;
        const int skin = model.nodes[size_t(instance.node)].skin;
        if (skin < 0) continue;
        if (size_t(skin) >= model.skins.size())
            return invalid_input(node_text(instance.node) + ": skin " + std::to_string(skin) + " does not exist");
        if (std::find(skins_used.begin(), skins_used.end(), skin) == skins_used.end()) skins_used.push_back(skin);
    }
    std::sort(skins_used.begin(), skins_used.end());
    for (int skin : skins_used)
        for (int joint : model.skins[size_t(skin)].joints) {
            if (joint < 0 || size_t(joint) >= node_count)
                return invalid_input("skin " + std::to_string(skin) + ": joint node " + std::to_string(joint) + " does not exist");
            needed[size_t(joint)] = 1;
        }
    for (size_t n = 0; n < node_count; ++n)
        if (needed[n])
            for (int p = parent[n]; p >= 0 && !needed[size_t(p)]; p = parent[size_t(p)]) needed[size_t(p)] = 1;
    // Parents first: depth first from the roots, each node before its children.
    std::vector<uint32_t> node_map(node_count, emesh::kNoIndex);
    std::vector<Mat4> global(node_count, identity_matrix());
    std::vector<int> stack;
    for (size_t n = node_count; n-- > 0;)
        if (parent[n] < 0) stack.push_back(int(n));
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        if (needed[size_t(n)]) {
            emesh::Node record{};
            Mat4 local;
            if (ImportError e = rest_trs(model.nodes[size_t(n)], n, record, local)) return e;
            const int p = parent[size_t(n)];
            record.parent = p < 0 ? emesh::kNoIndex : node_map[size_t(p)];
            global[size_t(n)] = p < 0 ? local : multiply(global[size_t(p)], local);
            node_map[size_t(n)] = uint32_t(rig.nodes.size());
            rig.nodes.push_back(record);
        }
        const std::vector<int>& children = model.nodes[size_t(n)].children;
        for (auto c = children.rbegin(); c != children.rend(); ++c) stack.push_back(*c);
    }
    // Joints: every used skin's, skin after skin.
    std::vector<uint32_t> skin_base(model.skins.size(), 0);
    for (int skin : skins_used) {
        const tinygltf::Skin& s = model.skins[size_t(skin)];
        skin_base[size_t(skin)] = uint32_t(rig.joints.size());
        std::vector<float> ibm;
        if (s.inverseBindMatrices >= 0) {
            const std::string where = "skin " + std::to_string(skin) + ": inverseBindMatrices";
            if (ImportError e = read_element_floats(model, s.inverseBindMatrices, where, TINYGLTF_TYPE_MAT4, ibm)) return e;
            if (ibm.size() != 16 * s.joints.size())
                return invalid_input(where + " has " + std::to_string(ibm.size() / 16) + " matrices for " +
                                     std::to_string(s.joints.size()) + " joints");
            for (float f : ibm)
                if (!std::isfinite(f)) return invalid_input(where + " holds a value that is not finite");
        }
        for (size_t j = 0; j < s.joints.size(); ++j) {
            emesh::Joint joint{node_map[size_t(s.joints[j])], {}};
            Mat4 m = identity_matrix();
            for (int k = 0; k < 16; ++k) {
                if (!ibm.empty()) m.m[k] = ibm[16 * j + size_t(k)];
                joint.inverse_bind[k] = float(m.m[k]);
            }
            rig.joints.push_back(joint);
            rig.rest_skin.push_back(to_array(multiply(global[size_t(s.joints[j])], m)));
        }
    }
    // Bindings, and the unskinned meshes' own joints and every instance's morph targets.
    std::vector<int> binding_of_node(node_count, -1);
    for (size_t i = 0; i < instances.size(); ++i) {
        const MeshInstance& instance = instances[i];
        const tinygltf::Node& node = model.nodes[size_t(instance.node)];
        InstanceBinding b;
        b.rig_node = node_map[size_t(instance.node)];
        b.node_rest_global = global[size_t(instance.node)];
        b.skinned = node.skin >= 0;
        if (b.skinned) {
            b.joint_base = skin_base[size_t(node.skin)];
            b.joint_count = uint32_t(model.skins[size_t(node.skin)].joints.size());
        } else {
            b.joint_base = uint32_t(rig.joints.size());
            emesh::Joint joint{b.rig_node, {}};
            for (int k = 0; k < 16; ++k) joint.inverse_bind[k] = k % 5 == 0 ? 1.0f : 0.0f;
            rig.joints.push_back(joint);
            rig.rest_skin.push_back(to_array(b.node_rest_global));
        }
        const tinygltf::Mesh& mesh = model.meshes[size_t(instance.mesh)];
        size_t targets = 0;
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            if (p && mesh.primitives[p].targets.size() != targets)
                return invalid_input("mesh " + std::to_string(instance.mesh) + ": its primitives have different numbers of morph targets");
            targets = mesh.primitives[p].targets.size();
        }
        for (const PrimitiveGeometry& g : meshes[size_t(instance.mesh)].primitives)
            if (g.target_positions.size() != targets) targets = 0;  // a Draco primitive's were dropped
        if (targets) {
            const std::vector<double>& given = node.weights.size() == targets ? node.weights : mesh.weights;
            if (given.size() != targets && !given.empty())
                warnings.push_back("mesh " + std::to_string(instance.mesh) + ": " + std::to_string(given.size()) +
                                   " default weights for " + std::to_string(targets) + " morph targets: 0 used");
            b.first_target = uint32_t(rig.targets.size());
            b.target_count = uint32_t(targets);
            for (size_t k = 0; k < targets; ++k) {
                const double w = given.size() == targets && std::isfinite(given[k]) ? given[k] : 0.0;
                b.default_weights.push_back(w);
                rig.targets.push_back({float(w), b.rig_node, uint32_t(k)});
            }
            if (binding_of_node[size_t(instance.node)] < 0) binding_of_node[size_t(instance.node)] = int(i);
        }
        bindings.push_back(std::move(b));
    }
    add_clips(model, node_map, bindings, binding_of_node, rig, warnings);
    return {};
}

}  // namespace gltf
}  // namespace inkbake
