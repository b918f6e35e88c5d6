#include "png_writer.h"

#include <unistd.h>

#include <cstdint>
#include <vector>

#include <stb_image_write.h>

#include "emesh.h"
#include "inkfin/failure.h"
#include "output_path.h"

namespace inkfin {

namespace {

void append_bytes(void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<uint8_t>*>(context);
    bytes->insert(bytes->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

}  // namespace

const std::vector<std::string>& image_extensions() {
    static const std::vector<std::string> extensions{".png"};
    return extensions;
}

void check_image_output(const std::string& path, const std::vector<std::string>& inputs) {
    // PNG bytes on a terminal are garbage on the screen, never what was meant.
    if (emesh::is_standard_output(path) && isatty(STDOUT_FILENO))
        throw Failure(kExitUsage, path, "standard output is a terminal; redirect it to a file or a pipe");
    const emesh::OutputRefusal refusal = emesh::check_output(path, inputs, image_extensions());
    if (refusal)
        throw Failure(ExitCode(refusal.exit_code()), path, refusal.message);
}

std::vector<uint8_t> encode_png(const Image& image, const std::string& subject) {
    std::vector<uint8_t> png;
    if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4))
        throw Failure(kExitIo, subject, "cannot encode the PNG");
    return png;
}

void write_png_atomic(const std::string& path, const Image& image) {
    const std::vector<uint8_t> png = encode_png(image, path);
    // The same replacement the .emesh writer uses (temporary beside it, fsync, rename; a symlink
    // written through), or standard output for "-": the bytes go out only once they all exist.
    const emesh::Error error = emesh::write_output(
        path, [&](int fd) { return emesh::write_stream(fd, png.data(), png.size()); });
    if (error) throw Failure(kExitIo, path, error.message);
}

}  // namespace inkfin
