// mapped_file.cpp — read-only whole-file memory maps (POSIX).
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "emesh.h"

namespace emesh {

MappedFile::~MappedFile() {
    if (data_ && size_) munmap(const_cast<uint8_t*>(data_), size_);
}

MappedFile::MappedFile(MappedFile&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0)) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this != &other) {
        if (data_ && size_) munmap(const_cast<uint8_t*>(data_), size_);
        data_ = std::exchange(other.data_, nullptr);
        size_ = std::exchange(other.size_, 0);
    }
    return *this;
}

Error MappedFile::map(const std::string& path) {
    *this = MappedFile();
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return {ErrorCode::io, std::string("cannot open: ") + std::strerror(errno)};
    struct stat st;
    if (fstat(fd, &st) != 0) {
        int e = errno;
        ::close(fd);
        return {ErrorCode::io, std::string("cannot stat: ") + std::strerror(e)};
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        return {ErrorCode::io, "not a regular file"};
    }
    if (st.st_size == 0) {  // mmap of zero bytes fails; an empty file is "truncated" to open()
        ::close(fd);
        return {};
    }
    void* p = mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    int e = errno;
    ::close(fd);  // the mapping keeps the file alive
    if (p == MAP_FAILED) return {ErrorCode::io, std::string("cannot map: ") + std::strerror(e)};
    data_ = static_cast<const uint8_t*>(p);
    size_ = size_t(st.st_size);
    return {};
}

}  // namespace emesh
