// gltf_buffer_files.cpp — tinygltf file system callbacks confined to the .gltf's folder.
#include "gltf_buffer_files.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "file_bytes.h"

namespace inkbake {
namespace gltf {
namespace {

BufferFileAccess& access_of(void* user_data) { return *static_cast<BufferFileAccess*>(user_data); }

std::string prefix_of(const std::string& base_dir) {
    return base_dir.back() == '/' ? base_dir : base_dir + "/";
}

// tinygltf joins the folder and the URI; gives the URI back, or false for a path elsewhere
// (tinygltf's second try, relative to the current directory).
bool uri_of(const BufferFileAccess& access, const std::string& path, std::string& uri) {
    const std::string prefix = prefix_of(access.base_dir);
    if (path.compare(0, prefix.size(), prefix) != 0) return false;
    uri = path.substr(prefix.size());
    return true;
}

// Regular files only: their size bounds the read. Anything else (a directory, a FIFO, a
// device such as /dev/zero) is refused with a reason.
bool is_regular_file(const std::string& path, uint64_t& size, std::string& reason) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) {
        reason = std::strerror(errno);
        return false;
    }
    if (!S_ISREG(info.st_mode)) {
        reason = "not a regular file";
        return false;
    }
    size = static_cast<uint64_t>(info.st_size);
    return true;
}

void remember_failure(BufferFileAccess& access, std::string uri, std::string reason) {
    access.failed_uri = std::move(uri);
    access.failure = std::move(reason);
}

bool file_exists(const std::string& path, void* user_data) {
    BufferFileAccess& access = access_of(user_data);
    std::string uri, reason;
    uint64_t size = 0;
    if (!uri_of(access, path, uri)) return false;
    if (is_regular_file(path, size, reason)) return true;
    remember_failure(access, uri, reason);
    return false;
}

// Buffer URIs need no expansion; tinygltf's own default does none either since CVE-2022-3008.
std::string expand_file_path(const std::string& path, void*) { return path; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user_data) {
    BufferFileAccess& access = access_of(user_data);
    std::string uri, reason;
    uint64_t size = 0;
    if (!uri_of(access, path, uri)) return false;
    if (!is_regular_file(path, size, reason)) {
        remember_failure(access, uri, reason);
        if (err) *err += reason;
        return false;
    }
    std::string bytes;
    uint64_t file_size = 0;
    if (ImportError error = read_file_head(path, static_cast<size_t>(size), bytes, file_size)) {
        remember_failure(access, uri, error.message);
        if (err) *err += error.message;
        return false;
    }
    out->assign(bytes.begin(), bytes.end());
    return true;
}

bool refuse_writing(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
    if (err) *err += "the importer writes no files";
    return false;
}

}  // namespace

std::string folder_of(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

tinygltf::FsCallbacks buffer_file_callbacks(BufferFileAccess& access) {
    tinygltf::FsCallbacks callbacks{};
    callbacks.FileExists = &file_exists;
    callbacks.ExpandFilePath = &expand_file_path;
    callbacks.ReadWholeFile = &read_whole_file;
    callbacks.WriteWholeFile = &refuse_writing;
    callbacks.user_data = &access;
    return callbacks;
}

}  // namespace gltf
}  // namespace inkbake
