// gltf_primitive.h — a glTF mesh's primitives as triangles.
//
// TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN become triangles (strips alternate their winding
// as the specification defines, so all triangles face the same way). POINTS and the LINES modes
// have no surface to bake: they are skipped and counted, for one warning per mode.
#pragma once

#include <string>
#include <vector>

#include "gltf_geometry.h"
#include "gltf_tinygltf.h"
#include "polygon_soup.h"

namespace inkbake {
namespace gltf {

// Primitives skipped for their mode, indexed by mode (POINTS 0 to LINE_STRIP 3).
struct SkippedModes {
    size_t count[4] = {0, 0, 0, 0};
    // "skipped 1 primitive of mode LINES", one line per mode that was skipped.
    void describe(std::vector<std::string>& warnings) const;
};

// Decodes every primitive of mesh `mesh_index` (which must be in range). Index values are
// checked against the primitive's vertex count. With `animation` (the file has skins, morph
// targets or clips) the skin attributes and morph targets are read too.
ImportError decode_mesh(const tinygltf::Model& model, int mesh_index, bool animation, MeshGeometry& out,
                        SkippedModes& skipped, std::vector<std::string>& warnings);

}  // namespace gltf
}  // namespace inkbake
