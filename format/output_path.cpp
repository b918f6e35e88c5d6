// output_path.cpp — the output checks shared by inkbake, inkview and `emesh export` (see
// output_path.h). Everything here looks at names and inodes only; nothing is opened, so a FIFO
// cannot block and a device is never touched.
#include "output_path.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>

namespace emesh {
namespace {

std::string folder_of(const std::string& path) {
    const size_t slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

// The extension of the last component, lower case, with its dot; "" when there is none.
std::string lower_extension(const std::string& path) {
    const size_t slash = path.rfind('/');
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    const size_t dot = name.rfind('.');
    if (dot == std::string::npos || dot == 0) return "";
    std::string extension = name.substr(dot);
    for (char& c : extension)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return extension;
}

// "a directory", "a FIFO", ...: what a non-regular file is, for the refusal.
const char* kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

bool same_inode(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

// The input that is the file `output` describes, or nullptr. An input that cannot be stat'ed is
// no match: the program reports it when it reads it.
const std::string* input_at(const struct stat& output, const std::vector<std::string>& inputs) {
    for (const std::string& input : inputs) {
        struct stat in {};
        if (::stat(input.c_str(), &in) == 0 && same_inode(in, output)) return &input;
    }
    return nullptr;
}

OutputRefusal refuse(OutputRefusal::Kind kind, std::string message) { return {kind, std::move(message)}; }

}  // namespace

bool is_standard_output(const std::string& path) { return path == "-"; }

std::string extension_list(const std::vector<std::string>& extensions) {
    std::string list;
    for (const std::string& e : extensions) list += (list.empty() ? "" : ", ") + e;
    return list;
}

Error resolve_symlinks(const std::string& path, std::string& target) {
    target = path;
    for (int depth = 0; depth < 40; ++depth) {  // Linux's own limit on links followed
        struct stat link {};
        if (::lstat(target.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) return {};
        char buffer[PATH_MAX];
        const ssize_t n = ::readlink(target.c_str(), buffer, sizeof buffer - 1);
        if (n < 0) return {ErrorCode::io, std::string("cannot read the symlink: ") + std::strerror(errno)};
        const std::string points_to(buffer, size_t(n));
        if (points_to.empty() || points_to[0] == '/') {
            target = points_to;
        } else {
            const std::string folder = folder_of(target);
            target = (folder == "/" ? "" : folder) + "/" + points_to;
        }
    }
    return {ErrorCode::io, "too many levels of symlinks"};
}

OutputRefusal check_output(const std::string& path, const std::vector<std::string>& inputs,
                           const std::vector<std::string>& extensions) {
    if (is_standard_output(path)) {
        // `emesh export a.emesh - >> a.emesh` would append to the mapped input.
        struct stat out {};
        if (::fstat(STDOUT_FILENO, &out) == 0 && S_ISREG(out.st_mode))
            if (const std::string* input = input_at(out, inputs))
                return refuse(OutputRefusal::usage, "standard output is the input '" + *input + "'");
        return {};
    }
    if (path.empty()) return refuse(OutputRefusal::usage, "the output name is empty");
    std::string target;
    if (Error e = resolve_symlinks(path, target)) return refuse(OutputRefusal::io, e.message);
    struct stat existing {};
    const bool exists = ::stat(target.c_str(), &existing) == 0;
    const int stat_errno = errno;
    // First, as the worst mistake (`inkbake same.obj -o same.obj` is one, whatever the name).
    if (exists)
        if (const std::string* input = input_at(existing, inputs))
            return refuse(OutputRefusal::usage, "is the same file as the input '" + *input +
                                                    "'; writing it would destroy the input");
    const std::string extension = lower_extension(path);
    if (std::find(extensions.begin(), extensions.end(), extension) == extensions.end())
        return refuse(OutputRefusal::usage, (extension.empty() ? std::string("has no extension")
                                                               : "cannot write '" + extension + "' files") +
                                                "; the output must end in " + extension_list(extensions));
    if (exists) {
        if (!S_ISREG(existing.st_mode))
            return refuse(OutputRefusal::io, std::string("is ") + kind_of(existing.st_mode) +
                                                 ", not a regular file; it is not written");
        if (::access(target.c_str(), W_OK) != 0)
            return refuse(OutputRefusal::io, std::string("is not writable (") + std::strerror(errno) +
                                                 "); a read-only file is not replaced");
    } else if (stat_errno != ENOENT) {
        return refuse(OutputRefusal::io, std::string("cannot look at it: ") + std::strerror(stat_errno));
    } else if (target != path) {
        return refuse(OutputRefusal::io, "is a symlink to '" + target + "', which does not exist");
    }
    // The replacement is created beside the target: a missing or closed folder is known now,
    // not after the work.
    const std::string folder = folder_of(target);
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        return refuse(OutputRefusal::io,
                      "cannot create a temporary file in '" + folder + "': " + std::strerror(errno));
    return {};
}

Error write_stream(int fd, const void* data, size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size) {
        const ssize_t n = ::write(fd, p, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            return {ErrorCode::io, std::string("cannot write: ") + std::strerror(errno)};
        }
        p += n;
        size -= size_t(n);
    }
    return {};
}

Error write_output(const std::string& path, const std::function<Error(int fd)>& write_contents) {
    if (!is_standard_output(path)) return write_atomically(path, write_contents);
    return write_contents(STDOUT_FILENO);
}

}  // namespace emesh
