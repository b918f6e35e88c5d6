// gltf_primitive.cpp — primitive modes to triangles, over accessors or a Draco stream.
#include "gltf_primitive.h"

#include <utility>

#include "file_bytes.h"
#include "gltf_accessor.h"
#include "gltf_draco.h"

namespace inkbake {
namespace gltf {
namespace {

const char* const kModeNames[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                  "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};

size_t triangle_count(int mode, size_t vertices) {
    if (mode == TINYGLTF_MODE_TRIANGLES) return vertices / 3;
    return vertices >= 3 ? vertices - 2 : 0;
}

// Appends the triangles that `mode` makes of the vertex sequence at(0) ... at(n - 1), in the
// order the glTF specification gives for each mode.
template <typename VertexAt>
void triangulate(int mode, size_t n, VertexAt at, std::vector<uint32_t>& out) {
    out.reserve(out.size() + 3 * triangle_count(mode, n));
    auto emit = [&](size_t a, size_t b, size_t c) {
        out.push_back(at(a));
        out.push_back(at(b));
        out.push_back(at(c));
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        for (size_t i = 0; i + 2 < n; i += 3) emit(i, i + 1, i + 2);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        // Every second triangle of a strip is listed against the winding; swap it back.
        for (size_t i = 0; i + 2 < n; ++i) {
            if (i % 2 == 0) {
                emit(i, i + 1, i + 2);
            } else {
                emit(i, i + 2, i + 1);
            }
        }
    } else {  // TRIANGLE_FAN
        for (size_t i = 1; i + 1 < n; ++i) emit(i, i + 1, 0);
    }
}

void note_leftover_vertices(int mode, size_t n, bool indexed, const std::string& where,
                            std::vector<std::string>& warnings) {
    const std::string what = indexed ? "indices" : "vertices";
    if (mode == TINYGLTF_MODE_TRIANGLES && n % 3 != 0) {
        warnings.push_back(where + ": " + std::to_string(n) + " " + what +
                           " are not a whole number of triangles; the last " +
                           std::to_string(n % 3) + " ignored");
    } else if (mode != TINYGLTF_MODE_TRIANGLES && n > 0 && n < 3) {
        warnings.push_back(where + ": a " + kModeNames[mode] + " of " + std::to_string(n) + " " +
                           what + " makes no triangle");
    }
}

ImportError decode_indexed(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                           const std::string& where, PrimitiveGeometry& out,
                           std::vector<std::string>& warnings) {
    std::vector<uint32_t> indices;
    ImportError error = read_indices(model, primitive.indices, where + ": indices", indices);
    if (error) return error;
    const size_t vertex_count = out.positions.size();
    for (size_t k = 0; k < indices.size(); ++k) {
        if (indices[k] >= vertex_count) {
            return invalid_input(where + ": index " + std::to_string(indices[k]) +
                                 " out of range (" + std::to_string(vertex_count) +
                                 " positions), element " + std::to_string(k) +
                                 " of indices accessor " + std::to_string(primitive.indices));
        }
    }
    note_leftover_vertices(primitive.mode, indices.size(), true, where, warnings);
    triangulate(
        primitive.mode, indices.size(), [&](size_t i) { return indices[i]; }, out.triangles);
    return {};
}

// JOINTS_n with WEIGHTS_n for n = 0, 1, ... while both are there, and every morph target's
// POSITION and NORMAL deltas: all one per position.
ImportError decode_animation_attributes(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                        const std::string& where, PrimitiveGeometry& out) {
    const size_t n = out.positions.size();
    std::vector<std::vector<uint32_t>> joints;
    std::vector<std::vector<float>> weights;
    for (int set = 0;; ++set) {
        auto j = primitive.attributes.find("JOINTS_" + std::to_string(set));
        auto w = primitive.attributes.find("WEIGHTS_" + std::to_string(set));
        if (j == primitive.attributes.end() || w == primitive.attributes.end()) break;
        const std::string jn = where + ": " + j->first, wn = where + ": " + w->first;
        joints.emplace_back();
        weights.emplace_back();
        if (ImportError e = read_joint_indices(model, j->second, jn, joints.back())) return e;
        if (ImportError e = read_element_floats(model, w->second, wn, TINYGLTF_TYPE_VEC4, weights.back())) return e;
        if (joints.back().size() != 4 * n || weights.back().size() != 4 * n) {
            return invalid_input(jn + " and " + w->first + " have " + std::to_string(joints.back().size() / 4) + " and " +
                                 std::to_string(weights.back().size() / 4) + " elements, POSITION has " + std::to_string(n));
        }
    }
    const size_t sets = joints.size();
    out.influence_sets = sets;
    out.joints.resize(n * 4 * sets);
    out.weights.resize(n * 4 * sets);
    for (size_t p = 0; p < n; ++p)
        for (size_t s = 0; s < sets; ++s)
            for (size_t c = 0; c < 4; ++c) {
                out.joints[(p * sets + s) * 4 + c] = joints[s][p * 4 + c];
                out.weights[(p * sets + s) * 4 + c] = weights[s][p * 4 + c];
            }
    for (size_t t = 0; t < primitive.targets.size(); ++t) {
        const auto& target = primitive.targets[t];
        out.target_positions.emplace_back();
        out.target_normals.emplace_back();
        for (const char* name : {"POSITION", "NORMAL"}) {
            auto it = target.find(name);
            if (it == target.end()) continue;
            std::vector<Vec3f>& deltas = name[0] == 'P' ? out.target_positions.back() : out.target_normals.back();
            const std::string what = where + ": target " + std::to_string(t) + " " + name;
            if (ImportError e = read_vec3_attribute(model, it->second, what, deltas)) return e;
            if (deltas.size() != n) {
                return invalid_input(what + " has " + std::to_string(deltas.size()) + " elements, POSITION has " +
                                     std::to_string(n));
            }
        }
    }
    return {};
}

ImportError decode_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                             const std::string& where, bool animation, PrimitiveGeometry& out,
                             std::vector<std::string>& warnings) {
    auto draco = primitive.extensions.find(kDracoExtension);
    if (draco != primitive.extensions.end()) {
        // The stream holds the connectivity as triangles, whatever the mode says.
        if (animation && !primitive.targets.empty()) {
            // Draco reorders the points, and the targets' accessors follow the original order.
            warnings.push_back(where + ": morph targets of a Draco primitive dropped (their order is not the stream's)");
        }
        return decode_draco_primitive(model, draco->second, where, animation, out);
    }
    auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) {
        warnings.push_back(where + " has no POSITION attribute: skipped");
        return {};
    }
    ImportError error =
        read_vec3_attribute(model, position->second, where + ": POSITION", out.positions);
    if (error) return error;
    auto normal = primitive.attributes.find("NORMAL");
    if (normal != primitive.attributes.end()) {
        error = read_vec3_attribute(model, normal->second, where + ": NORMAL", out.normals);
        if (error) return error;
        if (out.normals.size() != out.positions.size()) {
            return invalid_input(where + ": NORMAL has " + std::to_string(out.normals.size()) +
                                 " elements, POSITION has " + std::to_string(out.positions.size()));
        }
    }
    if (out.positions.size() > UINT32_MAX) {
        return invalid_input(where + ": " + std::to_string(out.positions.size()) +
                             " vertices, more than 32-bit indices can address");
    }
    if (animation) {
        if (ImportError error = decode_animation_attributes(model, primitive, where, out)) return error;
    }
    if (primitive.indices != -1) return decode_indexed(model, primitive, where, out, warnings);
    note_leftover_vertices(primitive.mode, out.positions.size(), false, where, warnings);
    triangulate(
        primitive.mode, out.positions.size(), [](size_t i) { return uint32_t(i); }, out.triangles);
    return {};
}

}  // namespace

void SkippedModes::describe(std::vector<std::string>& warnings) const {
    for (int mode = 0; mode < 4; ++mode) {
        if (count[mode] == 0) continue;
        warnings.push_back("skipped " + std::to_string(count[mode]) +
                           (count[mode] == 1 ? " primitive" : " primitives") + " of mode " +
                           kModeNames[mode]);
    }
}

ImportError decode_mesh(const tinygltf::Model& model, int mesh_index, bool animation, MeshGeometry& out,
                        SkippedModes& skipped, std::vector<std::string>& warnings) {
    const tinygltf::Mesh& mesh = model.meshes[size_t(mesh_index)];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        const tinygltf::Primitive& primitive = mesh.primitives[p];
        const std::string where =
            "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p);
        const int mode = primitive.mode;
        if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP) {
            ++skipped.count[mode];
            continue;
        }
        if (mode < TINYGLTF_MODE_TRIANGLES || mode > TINYGLTF_MODE_TRIANGLE_FAN) {
            return invalid_input(where + ": mode " + std::to_string(mode) +
                                 " is not a glTF primitive mode");
        }
        PrimitiveGeometry geometry;
        if (ImportError error = decode_primitive(model, primitive, where, animation, geometry, warnings)) {
            return error;
        }
        if (!geometry.triangles.empty()) out.primitives.push_back(std::move(geometry));
    }
    return {};
}

}  // namespace gltf
}  // namespace inkbake
