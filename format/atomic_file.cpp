// atomic_file.cpp — replacing a file so that readers and crashes see the old file or the new one,
// never a part: a temporary in the destination's directory, written, synced, renamed.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "emesh.h"

namespace emesh {

Error write_all(int fd, const void* data, size_t size, uint64_t offset) {
    const char* p = static_cast<const char*>(data);
    while (size) {
        ssize_t n = pwrite(fd, p, size, off_t(offset));
        if (n < 0) {
            if (errno == EINTR) continue;
            return {ErrorCode::io, std::string("cannot write: ") + std::strerror(errno)};
        }
        p += n;
        size -= size_t(n);
        offset += uint64_t(n);
    }
    return {};
}

Error write_atomically(const std::string& path, const std::function<Error(int fd)>& write_contents) {
    // The temporary lives beside the destination, so rename() is atomic (same file system).
    std::string dir = ".", base = path;
    if (size_t slash = path.rfind('/'); slash != std::string::npos) {
        dir = slash == 0 ? "/" : path.substr(0, slash);
        base = path.substr(slash + 1);
    }
    std::string tmp = (dir == "/" ? "" : dir) + "/." + base + ".tmp.XXXXXX";
    std::vector<char> tmp_name(tmp.begin(), tmp.end());
    tmp_name.push_back('\0');
    int fd = mkstemp(tmp_name.data());
    if (fd < 0) return {ErrorCode::io, "cannot create a temporary file in '" + dir + "': " + std::strerror(errno)};
    auto fail = [&](Error e) {
        ::close(fd);
        unlink(tmp_name.data());
        return e;
    };
    // mkstemp makes the file 0600; give it the mode a plain create would have.
    mode_t mask = umask(0);
    umask(mask);
    if (fchmod(fd, 0666 & ~mask) != 0) return fail({ErrorCode::io, std::string("cannot chmod: ") + std::strerror(errno)});
    Error written;
    try {
        written = write_contents(fd);
    } catch (...) {  // the caller hears of it, but no temporary stays behind
        ::close(fd);
        unlink(tmp_name.data());
        throw;
    }
    if (written) return fail(written);
    if (fsync(fd) != 0) return fail({ErrorCode::io, std::string("cannot sync: ") + std::strerror(errno)});
    if (::close(fd) != 0) {
        unlink(tmp_name.data());
        return {ErrorCode::io, std::string("cannot close: ") + std::strerror(errno)};
    }
    if (rename(tmp_name.data(), path.c_str()) != 0) {
        Error e{ErrorCode::io, std::string("cannot rename into place: ") + std::strerror(errno)};
        unlink(tmp_name.data());
        return e;
    }
    // Make the rename itself durable.
    int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        fsync(dfd);
        ::close(dfd);
    }
    return {};
}

}  // namespace emesh
