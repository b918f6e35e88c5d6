// gltf_load.h — running tinygltf on the prepared JSON (and the GLB's BIN chunk).
#pragma once

#include <string>
#include <vector>

#include "gltf_container.h"
#include "gltf_tinygltf.h"
#include "polygon_soup.h"

namespace inkbake {
namespace gltf {

// Loads the model with external buffers resolved against `base_dir`. tinygltf's warnings, and
// the errors it reports on a load it still completes, go to `warnings`, one line each. A buffer
// file that cannot be read is ImportError::io "cannot read buffer 'x.bin': why"; any other
// failure is tinygltf's message, on one line.
ImportError load_model(const std::string& prepared_json, const Container& container,
                       const std::string& base_dir, tinygltf::Model& model,
                       std::vector<std::string>& warnings);

}  // namespace gltf
}  // namespace inkbake
