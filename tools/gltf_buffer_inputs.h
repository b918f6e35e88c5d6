// gltf_buffer_inputs.h — the files a glTF asset reads besides itself (its external buffers), so
// that inkbake can refuse an output that would replace one of them before it reads anything.
#pragma once

#include <string>
#include <vector>

namespace inkbake {

// The external buffer files `path` names when it is a glTF (JSON text or GLB, told by its
// content as the importer tells it): each buffers[i].uri that is not a data: URI, decoded as
// tinygltf decodes it and joined to the file's folder, where the importer reads buffers from.
// Empty for any other file, or for a glTF that does not parse (the import reports that).
std::vector<std::string> gltf_buffer_inputs(const std::string& path);

}  // namespace inkbake
