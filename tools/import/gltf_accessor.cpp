// gltf_accessor.cpp — checked accessor reads: layout, bounds, sparse substitution, decoding.
#include "gltf_accessor.h"

#include <algorithm>
#include <cstring>

#include "file_bytes.h"
#include "gltf_messages.h"

namespace inkbake {
namespace gltf {
namespace {

size_t component_size(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // INT and DOUBLE are not glTF 2.0 accessor types
    }
}

std::string component_name(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_INT: return "INT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
        default: return std::to_string(type);
    }
}

std::string type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "type " + std::to_string(type);
    }
}

uint32_t read_uint(const unsigned char* p, int component_type) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return uint32_t(p[0]) | uint32_t(p[1]) << 8;
        default:
            return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 |
                   uint32_t(p[3]) << 24;
    }
}

// One component as a float; normalized integers map to [0, 1] or [-1, 1] as the glTF
// specification defines (signed values clamp at -1).
float read_component(const unsigned char* p, int component_type, bool normalized) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto v = static_cast<int8_t>(p[0]);
            return normalized ? std::max(v / 127.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0f : float(p[0]);
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const auto v =
                static_cast<int16_t>(read_uint(p, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
            return normalized ? std::max(v / 32767.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const uint32_t v = read_uint(p, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
            return normalized ? v / 65535.0f : float(v);
        }
        default: {  // FLOAT: the only other type the callers admit
            const uint32_t bits = read_uint(p, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
            float value;
            std::memcpy(&value, &bits, sizeof value);
            return value;
        }
    }
}

// `count` elements of `element_size` bytes, `stride` apart, from `first`. `first` is null for
// an accessor without a bufferView, whose elements read as zeros.
struct ElementRun {
    const unsigned char* first = nullptr;
    size_t count = 0;
    size_t stride = 0;
};

std::string bytes_needed(size_t offset, size_t count, size_t stride, size_t element_size) {
    const long double needed = static_cast<long double>(offset) +
                               static_cast<long double>(count - 1) * stride + element_size;
    if (needed > 1e18L) return "more than 10^18";
    return std::to_string(static_cast<unsigned long long>(needed));
}

// Places a run inside a buffer view. `stride` 0 means tightly packed.
ImportError locate_run(const tinygltf::Model& model, int view, size_t offset, size_t count,
                       size_t element_size, size_t stride, const std::string& what,
                       ElementRun& run) {
    const unsigned char* data = nullptr;
    size_t size = 0;
    if (ImportError error = locate_buffer_view(model, view, what, data, size)) return error;
    if (stride == 0) stride = element_size;
    if (stride < element_size) {
        return invalid_input(what + ": bufferView " + std::to_string(view) + " has byteStride " +
                             std::to_string(stride) + ", less than the " +
                             std::to_string(element_size) + "-byte element");
    }
    // Checked as subtractions from the known size, which cannot wrap.
    if (count > 0 && (offset > size || element_size > size - offset ||
                      count - 1 > (size - offset - element_size) / stride)) {
        return invalid_input(what + ": " + counted(count, "element", "elements") + " of " +
                             std::to_string(element_size) + " bytes, " + std::to_string(stride) +
                             " apart from byte " + std::to_string(offset) + ", need " +
                             bytes_needed(offset, count, stride, element_size) +
                             " bytes; bufferView " + std::to_string(view) + " has " +
                             std::to_string(size));
    }
    run.first = data + std::min(offset, size);
    run.count = count;
    run.stride = stride;
    return {};
}

struct ElementRule {
    const char* use;  // for messages: "a VEC3 attribute", "indices"
    int type;         // TINYGLTF_TYPE_*
    bool (*component_allowed)(int component_type);
};

bool vec3_component_allowed(int t) {
    return t == TINYGLTF_COMPONENT_TYPE_FLOAT || t == TINYGLTF_COMPONENT_TYPE_BYTE ||
           t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || t == TINYGLTF_COMPONENT_TYPE_SHORT ||
           t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
}

bool index_component_allowed(int t) {
    return t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
           t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

int component_count(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

// Animation data and weights: FLOAT, or normalized integers (KHR_mesh_quantization and the
// animation section allow them for weights and rotations; read_element_floats checks the flag).
bool float_or_normalized_allowed(int t) { return vec3_component_allowed(t); }

bool joint_component_allowed(int t) {
    return t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
}

// An accessor whose layout and bounds have been checked, ready to be walked.
struct CheckedAccessor {
    const tinygltf::Accessor* accessor = nullptr;
    std::string what;  // "mesh 0 primitive 0: POSITION accessor 2"
    size_t count = 0;
    ElementRun dense;
    ElementRun sparse_indices, sparse_values;  // empty unless the accessor is sparse
};

ImportError check_sparse(const tinygltf::Model& model, size_t element_size,
                         CheckedAccessor& checked) {
    const auto& sparse = checked.accessor->sparse;
    const std::string what = checked.what + " (sparse)";
    if (sparse.count < 0 || size_t(sparse.count) > checked.count) {
        return invalid_input(what + ": count " + std::to_string(sparse.count) +
                             " is not within the accessor's " + std::to_string(checked.count));
    }
    if (!index_component_allowed(sparse.indices.componentType)) {
        return invalid_input(what + ": index component type " +
                             component_name(sparse.indices.componentType) + " is not allowed");
    }
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) {
        return invalid_input(what + ": negative byteOffset");
    }
    // Sparse data is tightly packed: the specification forbids a byteStride there.
    ImportError error =
        locate_run(model, sparse.indices.bufferView, size_t(sparse.indices.byteOffset),
                   size_t(sparse.count), component_size(sparse.indices.componentType), /*stride=*/0,
                   what + " indices", checked.sparse_indices);
    if (error) return error;
    return locate_run(model, sparse.values.bufferView, size_t(sparse.values.byteOffset),
                      size_t(sparse.count), element_size, /*stride=*/0, what + " values",
                      checked.sparse_values);
}

ImportError check_accessor(const tinygltf::Model& model, int index, const std::string& where,
                           const ElementRule& rule, CheckedAccessor& checked) {
    if (index < 0 || size_t(index) >= model.accessors.size()) {
        return invalid_input(where + ": accessor " + std::to_string(index) + " out of range (" +
                             counted(model.accessors.size(), "accessor", "accessors") + ")");
    }
    const tinygltf::Accessor& accessor = model.accessors[size_t(index)];
    checked.accessor = &accessor;
    checked.what = where + " accessor " + std::to_string(index);
    checked.count = accessor.count;
    if (accessor.type != rule.type) {
        return invalid_input(checked.what + ": type " + type_name(accessor.type) + ", " +
                             type_name(rule.type) + " expected");
    }
    if (!rule.component_allowed(accessor.componentType)) {
        return invalid_input(checked.what + ": component type " +
                             component_name(accessor.componentType) + " is not allowed for " +
                             rule.use);
    }
    const size_t element_size =
        component_size(accessor.componentType) * size_t(component_count(rule.type));

    if (accessor.bufferView == -1) {
        if (checked.count > kMaxUnbackedElements) {
            return invalid_input(checked.what + " has no bufferView, and its count " +
                                 std::to_string(checked.count) + " is more than the " +
                                 std::to_string(kMaxUnbackedElements) +
                                 " such an accessor may have");
        }
        checked.dense.count = checked.count;
    } else {
        const int view = accessor.bufferView;
        const size_t stride = view >= 0 && size_t(view) < model.bufferViews.size()
                                  ? model.bufferViews[size_t(view)].byteStride
                                  : 0;
        ImportError error = locate_run(model, view, accessor.byteOffset, checked.count,
                                       element_size, stride, checked.what, checked.dense);
        if (error) return error;
    }
    if (accessor.sparse.isSparse) return check_sparse(model, element_size, checked);
    return {};
}

// Calls store(i, bytes) for every element i in order, then again for each sparse substitute;
// `bytes` is null for an element that reads as zero.
template <typename Store>
ImportError for_each_element(const CheckedAccessor& checked, Store store) {
    const ElementRun& dense = checked.dense;
    for (size_t i = 0; i < dense.count; ++i) {
        store(i, dense.first ? dense.first + i * dense.stride : nullptr);
    }
    const int index_type = checked.accessor->sparse.indices.componentType;
    for (size_t k = 0; k < checked.sparse_indices.count; ++k) {
        const uint32_t target =
            read_uint(checked.sparse_indices.first + k * checked.sparse_indices.stride, index_type);
        if (target >= checked.count) {
            return invalid_input(checked.what + " (sparse): index " + std::to_string(target) +
                                 " out of range (" + std::to_string(checked.count) + " elements)");
        }
        store(target, checked.sparse_values.first + k * checked.sparse_values.stride);
    }
    return {};
}

}  // namespace

ImportError locate_buffer_view(const tinygltf::Model& model, int view, const std::string& where,
                               const unsigned char*& data, size_t& size) {
    if (view < 0 || size_t(view) >= model.bufferViews.size()) {
        return invalid_input(where + ": bufferView " + std::to_string(view) + " out of range (" +
                             counted(model.bufferViews.size(), "bufferView", "bufferViews") + ")");
    }
    const tinygltf::BufferView& buffer_view = model.bufferViews[size_t(view)];
    const std::string what = where + ": bufferView " + std::to_string(view);
    if (buffer_view.buffer < 0 || size_t(buffer_view.buffer) >= model.buffers.size()) {
        return invalid_input(what + ": buffer " + std::to_string(buffer_view.buffer) +
                             " out of range (" +
                             counted(model.buffers.size(), "buffer", "buffers") + ")");
    }
    const std::vector<unsigned char>& bytes = model.buffers[size_t(buffer_view.buffer)].data;
    if (buffer_view.byteOffset > bytes.size() ||
        buffer_view.byteLength > bytes.size() - buffer_view.byteOffset) {
        return invalid_input(what + " (" + std::to_string(buffer_view.byteLength) +
                             " bytes from byte " + std::to_string(buffer_view.byteOffset) +
                             ") lies outside buffer " + std::to_string(buffer_view.buffer) + " (" +
                             std::to_string(bytes.size()) + " bytes)");
    }
    data = bytes.data() + buffer_view.byteOffset;
    size = buffer_view.byteLength;
    return {};
}

ImportError read_vec3_attribute(const tinygltf::Model& model, int accessor,
                                const std::string& where, std::vector<Vec3f>& out) {
    static const ElementRule rule{"a VEC3 attribute", TINYGLTF_TYPE_VEC3, &vec3_component_allowed};
    CheckedAccessor checked;
    if (ImportError error = check_accessor(model, accessor, where, rule, checked)) return error;
    const int type = checked.accessor->componentType;
    const bool normalized = checked.accessor->normalized;
    const size_t step = component_size(type);
    out.assign(checked.count, Vec3f{0, 0, 0});
    return for_each_element(checked, [&](size_t i, const unsigned char* p) {
        if (p) {
            out[i] = {read_component(p, type, normalized),
                      read_component(p + step, type, normalized),
                      read_component(p + 2 * step, type, normalized)};
        }
    });
}

ImportError read_element_floats(const tinygltf::Model& model, int accessor, const std::string& where,
                                int type, std::vector<float>& out) {
    const ElementRule rule{"animation data or weights", type, &float_or_normalized_allowed};
    CheckedAccessor checked;
    if (ImportError error = check_accessor(model, accessor, where, rule, checked)) return error;
    const int component = checked.accessor->componentType;
    const bool normalized = checked.accessor->normalized;
    if (component != TINYGLTF_COMPONENT_TYPE_FLOAT && !normalized) {
        return invalid_input(checked.what + ": component type " + component_name(component) +
                             " must be normalized here");
    }
    // A MAT4 of FLOAT has no column padding; integer MAT4s are refused by the rule's type use.
    if (type == TINYGLTF_TYPE_MAT4 && component != TINYGLTF_COMPONENT_TYPE_FLOAT) {
        return invalid_input(checked.what + ": MAT4 must be FLOAT");
    }
    const size_t n = size_t(component_count(type)), step = component_size(component);
    out.assign(checked.count * n, 0.0f);
    return for_each_element(checked, [&](size_t i, const unsigned char* p) {
        if (!p) return;
        for (size_t c = 0; c < n; ++c) out[i * n + c] = read_component(p + c * step, component, normalized);
    });
}

ImportError read_joint_indices(const tinygltf::Model& model, int accessor, const std::string& where,
                               std::vector<uint32_t>& out) {
    static const ElementRule rule{"JOINTS", TINYGLTF_TYPE_VEC4, &joint_component_allowed};
    CheckedAccessor checked;
    if (ImportError error = check_accessor(model, accessor, where, rule, checked)) return error;
    const int component = checked.accessor->componentType;
    const size_t step = component_size(component);
    out.assign(checked.count * 4, 0);
    return for_each_element(checked, [&](size_t i, const unsigned char* p) {
        if (!p) return;
        for (size_t c = 0; c < 4; ++c) out[i * 4 + c] = read_uint(p + c * step, component);
    });
}

ImportError read_indices(const tinygltf::Model& model, int accessor, const std::string& where,
                         std::vector<uint32_t>& out) {
    static const ElementRule rule{"indices", TINYGLTF_TYPE_SCALAR, &index_component_allowed};
    CheckedAccessor checked;
    if (ImportError error = check_accessor(model, accessor, where, rule, checked)) return error;
    const int type = checked.accessor->componentType;
    out.assign(checked.count, 0);
    return for_each_element(checked, [&](size_t i, const unsigned char* p) {
        if (p) out[i] = read_uint(p, type);
    });
}

}  // namespace gltf
}  // namespace inkbake
