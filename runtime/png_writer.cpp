#include "png_writer.h"

#include <cstdint>
#include <vector>

#include <stb_image_write.h>

#include "emesh.h"
#include "errors.h"

namespace inkfin {

namespace {

void append_bytes(void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<uint8_t>*>(context);
    bytes->insert(bytes->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

}  // namespace

void write_png_atomic(const std::string& path, const Image& image) {
    std::vector<uint8_t> png;
    if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4))
        throw Failure(kExitIo, path, "cannot encode the PNG");
    // The same replacement the .emesh writer uses: temporary beside it, fsync, rename.
    const emesh::Error error = emesh::write_atomically(
        path, [&](int fd) { return emesh::write_all(fd, png.data(), png.size(), 0); });
    if (error) throw Failure(kExitIo, path, error.message);
}

}  // namespace inkfin
