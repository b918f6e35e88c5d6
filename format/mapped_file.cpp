// mapped_file.cpp — read-only whole-file memory maps (POSIX), and the check that the file under a
// map is still the file that was mapped. What turns a truncation's SIGBUS into that check's
// error is the programs' business (support/truncation_guard.h), told of each map through the
// MappingWatcher.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <utility>

#include "emesh.h"

namespace emesh {
namespace {

std::atomic<MappingWatcher*> g_watcher{nullptr};

int64_t modification_ns(const struct stat& st) {
    return int64_t(st.st_mtim.tv_sec) * 1000000000 + int64_t(st.st_mtim.tv_nsec);
}

}  // namespace

void set_mapping_watcher(MappingWatcher* watcher) { g_watcher.store(watcher); }

void MappedFile::release() {
    if (watcher_) watcher_->unwatch(watch_handle_);
    if (data_ && size_) munmap(const_cast<uint8_t*>(data_), size_);
    if (fd_ >= 0) ::close(fd_);
    data_ = nullptr;
    size_ = 0;
    fd_ = -1;
    watcher_ = nullptr;
    watch_handle_ = -1;
    mtime_ns_ = 0;
}

MappedFile::~MappedFile() { release(); }

MappedFile::MappedFile(MappedFile&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      fd_(std::exchange(other.fd_, -1)),
      watcher_(std::exchange(other.watcher_, nullptr)),
      watch_handle_(std::exchange(other.watch_handle_, -1)),
      mtime_ns_(std::exchange(other.mtime_ns_, 0)) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this != &other) {
        release();
        data_ = std::exchange(other.data_, nullptr);
        size_ = std::exchange(other.size_, 0);
        fd_ = std::exchange(other.fd_, -1);
        watcher_ = std::exchange(other.watcher_, nullptr);
        watch_handle_ = std::exchange(other.watch_handle_, -1);
        mtime_ns_ = std::exchange(other.mtime_ns_, 0);
    }
    return *this;
}

Error MappedFile::map(const std::string& path, Prefault prefault) {
    release();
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
    const int populate = prefault == Prefault::all ? MAP_POPULATE : 0;
    void* p = mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE | populate, fd, 0);
    if (p == MAP_FAILED) {
        int e = errno;
        ::close(fd);
        return {ErrorCode::io, std::string("cannot map: ") + std::strerror(e)};
    }
    data_ = static_cast<const uint8_t*>(p);
    size_ = size_t(st.st_size);
    fd_ = fd;
    mtime_ns_ = modification_ns(st);
    if (MappingWatcher* watcher = g_watcher.load()) {
        watch_handle_ = watcher->watch(data_, size_);
        if (watch_handle_ >= 0) watcher_ = watcher;
    }
    return {};
}

Error MappedFile::check_unchanged() const {
    if (fd_ < 0) return {};
    if (watcher_ && watcher_->damaged(watch_handle_))
        return {ErrorCode::io, "changed while being read: it was truncated below its " +
                                   std::to_string(size_) + " mapped bytes"};
    struct stat st;
    if (fstat(fd_, &st) != 0) return {ErrorCode::io, std::string("cannot stat: ") + std::strerror(errno)};
    if (uint64_t(st.st_size) != size_)
        return {ErrorCode::io, "changed while being read: " + std::to_string(st.st_size) +
                                   " bytes now, " + std::to_string(size_) + " when mapped"};
    if (modification_ns(st) != mtime_ns_)
        return {ErrorCode::io, "changed while being read: it was rewritten in place"};
    return {};
}

}  // namespace emesh
