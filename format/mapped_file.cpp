// mapped_file.cpp — read-only whole-file memory maps (POSIX), and the guard that turns a file
// truncated under its map from a SIGBUS crash into an error the reader can report.
#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <utility>

#include "emesh.h"

namespace emesh {
namespace {

// The live mappings the SIGBUS handler may repair. A fixed table of lock-free atomics, because a
// signal handler can neither lock nor allocate. A mapping that finds the table full is simply
// unguarded (64 files mapped at once is far beyond what the tools do).
struct GuardSlot {
    std::atomic<bool> used{false};
    std::atomic<uintptr_t> begin{0};  // 0 while the slot is being filled or emptied
    std::atomic<uintptr_t> end{0};    // one past the last mapped page
    std::atomic<bool> damaged{false};
};
constexpr int kGuardSlots = 64;
GuardSlot g_slots[kGuardSlots];
uintptr_t g_page_size = 4096;
struct sigaction g_previous_action;
std::once_flag g_install_once;

int register_mapping(const uint8_t* data, size_t size) {
    for (int i = 0; i < kGuardSlots; ++i) {
        bool expected = false;
        if (!g_slots[i].used.compare_exchange_strong(expected, true)) continue;
        const uintptr_t begin = reinterpret_cast<uintptr_t>(data);
        g_slots[i].damaged.store(false);
        g_slots[i].end.store((begin + size + g_page_size - 1) & ~(g_page_size - 1));
        g_slots[i].begin.store(begin);
        return i;
    }
    return -1;
}

void unregister_mapping(int slot) {
    if (slot < 0) return;
    g_slots[slot].begin.store(0);
    g_slots[slot].end.store(0);
    g_slots[slot].used.store(false);
}

void forward_to_previous(int sig, siginfo_t* info, void* context) {
    if ((g_previous_action.sa_flags & SA_SIGINFO) && g_previous_action.sa_sigaction) {
        g_previous_action.sa_sigaction(sig, info, context);
    } else if (g_previous_action.sa_handler != SIG_DFL && g_previous_action.sa_handler != SIG_IGN) {
        g_previous_action.sa_handler(sig);
    } else {
        // Default action: returning re-executes the faulting access, which now kills the program
        // as it would have without this handler.
        signal(sig, SIG_DFL);
    }
}

void on_sigbus(int sig, siginfo_t* info, void* context) {
    const uintptr_t address = reinterpret_cast<uintptr_t>(info->si_addr);
    for (GuardSlot& slot : g_slots) {
        const uintptr_t begin = slot.begin.load();
        const uintptr_t end = slot.end.load();
        if (begin == 0 || address < begin || address >= end) continue;
        // Zero pages over the faulting page and everything after it in this mapping: the reader
        // sees zeros from here on, and one fault per mapping is enough.
        const uintptr_t page = address & ~(g_page_size - 1);
        void* zeros = mmap(reinterpret_cast<void*>(page), end - page, PROT_READ,
                           MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0);
        if (zeros == MAP_FAILED) break;
        slot.damaged.store(true);
        return;
    }
    forward_to_previous(sig, info, context);
}

int64_t modification_ns(const struct stat& st) {
    return int64_t(st.st_mtim.tv_sec) * 1000000000 + int64_t(st.st_mtim.tv_nsec);
}

}  // namespace

void install_truncation_guard() {
    std::call_once(g_install_once, [] {
        const long page = sysconf(_SC_PAGESIZE);
        if (page > 0) g_page_size = uintptr_t(page);
        struct sigaction action;
        std::memset(&action, 0, sizeof action);
        action.sa_sigaction = on_sigbus;
        action.sa_flags = SA_SIGINFO;
        sigemptyset(&action.sa_mask);
        sigaction(SIGBUS, &action, &g_previous_action);
    });
}

void MappedFile::release() {
    unregister_mapping(guard_slot_);
    if (data_ && size_) munmap(const_cast<uint8_t*>(data_), size_);
    if (fd_ >= 0) ::close(fd_);
    data_ = nullptr;
    size_ = 0;
    fd_ = -1;
    guard_slot_ = -1;
    mtime_ns_ = 0;
}

MappedFile::~MappedFile() { release(); }

MappedFile::MappedFile(MappedFile&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      fd_(std::exchange(other.fd_, -1)),
      guard_slot_(std::exchange(other.guard_slot_, -1)),
      mtime_ns_(std::exchange(other.mtime_ns_, 0)) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this != &other) {
        release();
        data_ = std::exchange(other.data_, nullptr);
        size_ = std::exchange(other.size_, 0);
        fd_ = std::exchange(other.fd_, -1);
        guard_slot_ = std::exchange(other.guard_slot_, -1);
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
    guard_slot_ = register_mapping(data_, size_);
    return {};
}

Error MappedFile::check_unchanged() const {
    if (fd_ < 0) return {};
    if (guard_slot_ >= 0 && g_slots[guard_slot_].damaged.load())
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
