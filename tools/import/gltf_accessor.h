// gltf_accessor.h — reading accessors and buffer views, with every index, offset, length and
// stride checked against the bytes the buffers actually hold.
//
// tinygltf parses these fields but checks none of them against the data; all of that happens
// here, in 64-bit arithmetic written so that it cannot overflow. Values are decoded byte by byte
// as little-endian, whatever the host.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gltf_tinygltf.h"
#include "polygon_soup.h"

namespace inkbake {
namespace gltf {

// An accessor without a bufferView holds no bytes of its own (it reads as zeros, plus its
// sparse values), so nothing in the file bounds its count. It may not exceed this.
constexpr size_t kMaxUnbackedElements = size_t(1) << 24;

// The bytes of buffer view `view`. `where` starts error messages ("mesh 0 primitive 0: Draco").
ImportError locate_buffer_view(const tinygltf::Model& model, int view, const std::string& where,
                               const unsigned char*& data, size_t& size);

// A VEC3 attribute (POSITION or NORMAL): FLOAT, or BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT
// as KHR_mesh_quantization allows, each normalized or not. Sparse accessors are applied.
// `where` names the use, e.g. "mesh 0 primitive 0: POSITION".
ImportError read_vec3_attribute(const tinygltf::Model& model, int accessor,
                                const std::string& where, std::vector<Vec3f>& out);

// A SCALAR index accessor of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT. Values are not
// range-checked here: only the primitive knows how many vertices there are.
ImportError read_indices(const tinygltf::Model& model, int accessor, const std::string& where,
                         std::vector<uint32_t>& out);

// An accessor of `type` (TINYGLTF_TYPE_SCALAR, VEC3, VEC4 or MAT4) as floats, the components of
// each element in order: FLOAT, or normalized integers (weights, quantized rotations); MAT4 only
// as FLOAT. Sparse accessors are applied.
ImportError read_element_floats(const tinygltf::Model& model, int accessor, const std::string& where,
                                int type, std::vector<float>& out);

// A JOINTS_n attribute: VEC4 of UNSIGNED_BYTE or UNSIGNED_SHORT, four per element. Not
// range-checked here: only the skin knows how many joints there are.
ImportError read_joint_indices(const tinygltf::Model& model, int accessor, const std::string& where,
                               std::vector<uint32_t>& out);

}  // namespace gltf
}  // namespace inkbake
