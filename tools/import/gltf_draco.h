// gltf_draco.h — KHR_draco_mesh_compression primitives, decoded with Draco.
//
// Debian's tinygltf is built without Draco, so the importer decodes the extension itself: the
// extension names a bufferView holding a Draco mesh, and maps glTF attribute names to the
// Draco attributes' unique ids. The accessors of such a primitive only describe the decoded
// result; the data comes from the stream.
#pragma once

#include <string>

#include "gltf_geometry.h"
#include "gltf_tinygltf.h"
#include "polygon_soup.h"

namespace inkbake {
namespace gltf {

constexpr const char* kDracoExtension = "KHR_draco_mesh_compression";

// Decodes positions, normals (when the extension maps NORMAL) and triangles. `where` starts
// error messages ("mesh 0 primitive 0").
// The stream's triangles, POSITION and NORMAL; with `animation`, also every JOINTS_n and
// WEIGHTS_n set the extension maps (PrimitiveGeometry's layout).
ImportError decode_draco_primitive(const tinygltf::Model& model, const tinygltf::Value& extension,
                                   const std::string& where, bool animation, PrimitiveGeometry& out);

}  // namespace gltf
}  // namespace inkbake
