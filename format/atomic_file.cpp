// atomic_file.cpp — replacing a file so that readers and crashes see the old file or the new one,
// never a part: a temporary in the destination's directory, written, synced, renamed. A symlink
// is written through (its target is replaced, the link stays) and a replaced file keeps its mode.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "emesh.h"
#include "output_path.h"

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
    // A symlink stays a link: the file it names is what gets replaced (editors do the same).
    std::string target;
    if (Error e = resolve_symlinks(path, target)) return e;
    // Only a regular file is ever replaced: renaming over a device, a FIFO or a socket would
    // put a plain file where the system (or another program) expects something else.
    struct stat existing {};
    const bool replacing = ::stat(target.c_str(), &existing) == 0;
    if (replacing && !S_ISREG(existing.st_mode)) return {ErrorCode::io, "is not a regular file; it is not written"};
    // The temporary lives beside the destination, so rename() is atomic (same file system).
    std::string dir = ".", base = target;
    if (size_t slash = target.rfind('/'); slash != std::string::npos) {
        dir = slash == 0 ? "/" : target.substr(0, slash);
        base = target.substr(slash + 1);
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
    // mkstemp makes the file 0600. A replaced file keeps its permission bits (and its owner and
    // group where we may give them: as root, or a group we are in); a new one gets the mode a
    // plain create would have. Set-id bits are not carried over: the owner may have changed.
    mode_t mode;
    if (replacing) {
        mode = existing.st_mode & 0777;
        if (fchown(fd, existing.st_uid, existing.st_gid) != 0 && fchown(fd, uid_t(-1), existing.st_gid) != 0) {
            // Not ours to give: the new file belongs to whoever writes it, as with any save.
        }
    } else {
        const mode_t mask = umask(0);
        umask(mask);
        mode = 0666 & ~mask;
    }
    if (fchmod(fd, mode) != 0) return fail({ErrorCode::io, std::string("cannot chmod: ") + std::strerror(errno)});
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
    if (rename(tmp_name.data(), target.c_str()) != 0) {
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
