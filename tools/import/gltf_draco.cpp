// gltf_draco.cpp — one Draco stream to positions, normals and triangles.
#include "gltf_draco.h"

#include <draco/compression/decode.h>

#include <memory>

#include "file_bytes.h"
#include "gltf_accessor.h"

namespace inkbake {
namespace gltf {
namespace {

// An integer member of a JSON object kept by tinygltf, or false.
bool integer_member(const tinygltf::Value& object, const char* key, int& value) {
    if (!object.IsObject() || !object.Has(key)) return false;
    const tinygltf::Value& member = object.Get(key);
    if (!member.IsInt()) return false;
    value = member.Get<int>();
    return true;
}

// Reads an attribute of `components` components for every point of the decoded mesh, as floats.
ImportError read_point_floats(const draco::Mesh& mesh, int unique_id, const std::string& name,
                              const std::string& where, int components, std::vector<float>& out) {
    const std::string what =
        where + ": Draco attribute " + std::to_string(unique_id) + " (" + name + ")";
    const draco::PointAttribute* attribute =
        unique_id < 0 ? nullptr : mesh.GetAttributeByUniqueId(uint32_t(unique_id));
    if (attribute == nullptr) return invalid_input(what + " is not in the Draco stream");
    if (attribute->num_components() != components) {
        return invalid_input(what + " has " + std::to_string(attribute->num_components()) +
                             " components, " + std::to_string(components) + " expected");
    }
    const uint32_t point_count = mesh.num_points();
    // mapped_index() does not check its argument; an explicit map must cover every point.
    if (!attribute->is_mapping_identity() && attribute->indices_map_size() < point_count) {
        return invalid_input(what + " maps " + std::to_string(attribute->indices_map_size()) +
                             " of " + std::to_string(point_count) + " points");
    }
    out.resize(size_t(point_count) * size_t(components));
    for (uint32_t i = 0; i < point_count; ++i) {
        const draco::AttributeValueIndex value = attribute->mapped_index(draco::PointIndex(i));
        if (value.value() >= attribute->size() ||
            !attribute->ConvertValue<float>(value, int8_t(components), out.data() + size_t(i) * size_t(components))) {
            return invalid_input(what + ": point " + std::to_string(i) + " has no readable value");
        }
    }
    return {};
}

ImportError read_point_attribute(const draco::Mesh& mesh, int unique_id, const char* name,
                                 const std::string& where, std::vector<Vec3f>& out) {
    std::vector<float> xyz;
    if (ImportError error = read_point_floats(mesh, unique_id, name, where, 3, xyz)) return error;
    out.resize(xyz.size() / 3);
    for (size_t i = 0; i < out.size(); ++i) out[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    return {};
}

// Every JOINTS_n / WEIGHTS_n pair the extension maps, interleaved per point as
// PrimitiveGeometry keeps them.
ImportError read_point_skin(const draco::Mesh& mesh, const tinygltf::Value& attributes,
                            const std::string& where, PrimitiveGeometry& out) {
    std::vector<std::vector<float>> joints, weights;
    for (int set = 0;; ++set) {
        int joint_id = -1, weight_id = -1;
        const std::string n = std::to_string(set);
        if (!integer_member(attributes, ("JOINTS_" + n).c_str(), joint_id) ||
            !integer_member(attributes, ("WEIGHTS_" + n).c_str(), weight_id)) break;
        joints.emplace_back();
        weights.emplace_back();
        if (ImportError e = read_point_floats(mesh, joint_id, "JOINTS_" + n, where, 4, joints.back())) return e;
        if (ImportError e = read_point_floats(mesh, weight_id, "WEIGHTS_" + n, where, 4, weights.back())) return e;
    }
    const size_t sets = joints.size(), points = mesh.num_points();
    out.influence_sets = sets;
    out.joints.assign(points * 4 * sets, 0);
    out.weights.assign(points * 4 * sets, 0.0f);
    for (size_t p = 0; p < points; ++p)
        for (size_t s = 0; s < sets; ++s)
            for (size_t c = 0; c < 4; ++c) {
                const float j = joints[s][p * 4 + c];
                out.joints[(p * sets + s) * 4 + c] = j >= 0 && j < 65536.0f ? uint32_t(j) : UINT32_MAX;
                out.weights[(p * sets + s) * 4 + c] = weights[s][p * 4 + c];
            }
    return {};
}

}  // namespace

ImportError decode_draco_primitive(const tinygltf::Model& model, const tinygltf::Value& extension,
                                   const std::string& where, bool animation, PrimitiveGeometry& out) {
    const std::string what = where + ": " + kDracoExtension;
    int view = -1, position_id = -1, normal_id = -1;
    if (!integer_member(extension, "bufferView", view)) {
        return invalid_input(what + " has no integer bufferView");
    }
    const tinygltf::Value no_attributes;
    const tinygltf::Value& attributes =
        extension.Has("attributes") ? extension.Get("attributes") : no_attributes;
    if (!integer_member(attributes, "POSITION", position_id)) {
        return invalid_input(what + " maps no POSITION attribute");
    }
    const bool has_normals = integer_member(attributes, "NORMAL", normal_id);

    const unsigned char* data = nullptr;
    size_t size = 0;
    if (ImportError error = locate_buffer_view(model, view, what, data, size)) return error;
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(data), size);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) {
        return invalid_input(what + ": Draco cannot decode bufferView " + std::to_string(view) +
                             ": " + decoded.status().error_msg_string());
    }
    const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    if (!mesh) return invalid_input(what + ": Draco returned no mesh");

    ImportError error = read_point_attribute(*mesh, position_id, "POSITION", where, out.positions);
    if (!error && has_normals) {
        error = read_point_attribute(*mesh, normal_id, "NORMAL", where, out.normals);
    }
    if (!error && animation) error = read_point_skin(*mesh, attributes, where, out);
    if (error) return error;

    const uint32_t point_count = mesh->num_points();
    out.triangles.resize(size_t(mesh->num_faces()) * 3);
    for (uint32_t f = 0; f < mesh->num_faces(); ++f) {
        const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(f));
        for (int corner = 0; corner < 3; ++corner) {
            const uint32_t point = face[size_t(corner)].value();
            if (point >= point_count) {
                return invalid_input(what + ": face " + std::to_string(f) + " uses point " +
                                     std::to_string(point) + " of " + std::to_string(point_count));
            }
            out.triangles[size_t(f) * 3 + size_t(corner)] = point;
        }
    }
    return {};
}

}  // namespace gltf
}  // namespace inkbake
