// truncation_guard.cpp — see truncation_guard.h.
#include "truncation_guard.h"

#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <mutex>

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

class SlotTable final : public MappingWatcher {
public:
    int watch(const uint8_t* data, size_t size) override {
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

    void unwatch(int slot) override {
        if (slot < 0) return;
        g_slots[slot].begin.store(0);
        g_slots[slot].end.store(0);
        g_slots[slot].used.store(false);
    }

    bool damaged(int slot) const override { return slot >= 0 && g_slots[slot].damaged.load(); }
};
SlotTable g_table;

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
        set_mapping_watcher(&g_table);  // after the handler, so no watched map is ever unprotected
    });
}

}  // namespace emesh
