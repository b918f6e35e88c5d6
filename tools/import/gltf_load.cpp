// gltf_load.cpp — tinygltf with our file access, and its messages turned into ours.
#include "gltf_load.h"

#include <cstdint>

#include "file_bytes.h"
#include "gltf_buffer_files.h"

namespace inkbake {
namespace gltf {
namespace {

// The bake needs no pixels. The pre-pass removed the images already; this loader stays as the
// backstop so that no image, however broken, can fail a load.
bool accept_any_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                      const unsigned char*, int, void*) {
    return true;
}

// tinygltf ends most messages with '\n' and sometimes joins several; split them into lines.
std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
        if (!line.empty()) lines.push_back(std::move(line));
        start = end + 1;
    }
    return lines;
}

std::string one_line(const std::string& text) {
    std::string joined;
    for (const std::string& line : lines_of(text)) joined += (joined.empty() ? "" : "; ") + line;
    return joined.empty() ? "tinygltf could not read the file (it gave no reason)" : joined;
}

}  // namespace

ImportError load_model(const std::string& prepared_json, const Container& container,
                       const std::string& base_dir, tinygltf::Model& model,
                       std::vector<std::string>& warnings) {
    tinygltf::TinyGLTF loader;
    BufferFileAccess access;
    access.base_dir = base_dir;
    loader.SetFsCallbacks(buffer_file_callbacks(access));
    loader.SetImageLoader(&accept_any_image, nullptr);

    std::string err, warn;
    bool loaded = false;
    if (container.binary) {
        std::string glb;
        if (ImportError error = build_glb(prepared_json, container, glb)) return error;
        loaded = loader.LoadBinaryFromMemory(&model, &err, &warn,
                                             reinterpret_cast<const unsigned char*>(glb.data()),
                                             static_cast<unsigned int>(glb.size()), base_dir);
    } else {
        if (prepared_json.size() > UINT32_MAX) {
            return invalid_input("glTF JSON of " + std::to_string(prepared_json.size()) +
                                 " bytes is more than tinygltf reads (4 GiB)");
        }
        loaded =
            loader.LoadASCIIFromString(&model, &err, &warn, prepared_json.data(),
                                       static_cast<unsigned int>(prepared_json.size()), base_dir);
    }

    for (std::string& line : lines_of(warn)) warnings.push_back(std::move(line));
    if (!loaded) {
        // Images are gone, so the only files tinygltf reads are buffers, and a buffer it cannot
        // read always ends the load.
        if (!access.failed_uri.empty()) {
            return ImportError{ImportError::io,
                               "cannot read buffer '" + access.failed_uri + "': " + access.failure};
        }
        return invalid_input(one_line(err));
    }
    // tinygltf completes some loads with errors, e.g. it drops a primitive it cannot parse.
    for (std::string& line : lines_of(err)) warnings.push_back(std::move(line));
    return {};
}

}  // namespace gltf
}  // namespace inkbake
