#include "png_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include <stb_image_write.h>

#include "errors.h"

namespace inkfin {

namespace {

void append_bytes(void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<uint8_t>*>(context);
    bytes->insert(bytes->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

[[noreturn]] void fail(const std::string& path, const std::string& temporary, const std::string& what) {
    if (!temporary.empty()) ::unlink(temporary.c_str());
    throw Failure(kExitIo, path, what);
}

}  // namespace

void write_png_atomic(const std::string& path, const Image& image) {
    std::vector<uint8_t> png;
    if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4))
        fail(path, "", "cannot encode the PNG");

    const std::string temporary = path + ".tmp." + std::to_string(::getpid());
    int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail(path, "", std::string("cannot create a file beside it: ") + std::strerror(errno));
    size_t written = 0;
    while (written < png.size()) {
        ssize_t n = ::write(fd, png.data() + written, png.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            std::string reason = std::strerror(errno);
            ::close(fd);
            fail(path, temporary, "cannot write: " + reason);
        }
        written += size_t(n);
    }
    if (::fsync(fd) != 0) {
        std::string reason = std::strerror(errno);
        ::close(fd);
        fail(path, temporary, "cannot sync: " + reason);
    }
    if (::close(fd) != 0) fail(path, temporary, std::string("cannot close: ") + std::strerror(errno));
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
        fail(path, temporary, std::string("cannot rename the temporary into place: ") + std::strerror(errno));
}

}  // namespace inkfin
