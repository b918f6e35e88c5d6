// gltf_buffer_files.h — how tinygltf may reach external buffer files (buffer.uri "x.bin").
//
// tinygltf's default file system callbacks look for a relative URI next to the .gltf and then
// in the current directory, and read whatever the path names, a FIFO or /dev/zero included.
// These look next to the .gltf only, read regular files only (so a read is bounded by the
// file's size), and remember what failed so the importer can report a missing buffer as an
// I/O error naming the URI.
#pragma once

#include <string>

#include "gltf_tinygltf.h"

namespace inkbake {
namespace gltf {

struct BufferFileAccess {
    std::string base_dir;    // the .gltf's folder, without a trailing '/' (unless it is "/")
    std::string failed_uri;  // the last URI that could not be read, as tinygltf decoded it
    std::string failure;     // why, e.g. "No such file or directory"
};

// The folder of `path` ("." for a bare file name).
std::string folder_of(const std::string& path);

// Callbacks reading through `access`, which must outlive the tinygltf load.
tinygltf::FsCallbacks buffer_file_callbacks(BufferFileAccess& access);

}  // namespace gltf
}  // namespace inkbake
