// gltf_messages.h — wording shared by the glTF importer's error messages.
#pragma once

#include <cstddef>
#include <string>

namespace inkbake {
namespace gltf {

// "1 node", "3 nodes": counts in messages read as sentences.
inline std::string counted(size_t n, const char* singular, const char* plural) {
    return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

}  // namespace gltf
}  // namespace inkbake
