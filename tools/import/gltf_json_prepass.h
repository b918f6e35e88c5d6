// gltf_json_prepass.h — the glTF JSON, read once before tinygltf reads it, and rewritten so that
// tinygltf only sees what the importer uses.
//
// Why a rewrite instead of feeding tinygltf the file as it is:
// - tinygltf 2.7 without Draco refuses every KHR_draco_mesh_compression primitive: its indices
//   accessor has no bufferView (the data is in the Draco stream), which tinygltf treats as an
//   error. The pre-pass drops `indices` from those primitives; gltf_draco.cpp decodes them.
// - Images, materials, textures, animations, skins and cameras are ignored by the bake, but a
//   malformed one (or an image file that is missing) fails tinygltf's whole load. They are
//   removed, and what was present becomes one warning each.
// - tinygltf converts `extras` and `extensions` recursively, so absurdly deep JSON would
//   overflow its stack; nesting is limited here, before anything recursive runs.
// - A required extension that changes the geometry and that we cannot decode must be an error,
//   not a silently wrong mesh.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "polygon_soup.h"

namespace inkbake {
namespace gltf {

// Deeper nesting than this is refused. Real assets nest about 8 levels; user `extras` may add a
// few more.
constexpr int kMaxJsonDepth = 256;

ImportError prepare_json(const char* json, size_t size, std::string& prepared,
                         std::vector<std::string>& warnings);

}  // namespace gltf
}  // namespace inkbake
