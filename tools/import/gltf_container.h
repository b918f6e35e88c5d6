// gltf_container.h — the two ways a glTF asset is stored: JSON text (.gltf), or the binary
// container (.glb) with a JSON chunk and an optional BIN chunk.
//
// The container is told by its first bytes ("glTF"), not by the file's extension. The GLB
// structure is checked here, completely, before tinygltf sees it: tinygltf 2.7 lets a BIN
// chunk reach up to 8 bytes past the end of the data it was given.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "polygon_soup.h"

namespace inkbake {
namespace gltf {

// Views into the file's bytes; valid while those bytes live.
struct Container {
    bool binary = false;
    const char* json = nullptr;
    size_t json_size = 0;
    bool has_bin_chunk = false;
    const unsigned char* bin = nullptr;
    size_t bin_size = 0;
};

ImportError split_container(const std::string& bytes, Container& out,
                            std::vector<std::string>& warnings);

// A well-formed GLB holding `json` and the container's BIN chunk (if any), padded as the format
// asks, for tinygltf's LoadBinaryFromMemory. Fails when the result would not fit the 32-bit
// length field.
ImportError build_glb(const std::string& json, const Container& container, std::string& glb);

}  // namespace gltf
}  // namespace inkbake
