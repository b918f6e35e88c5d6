// huge_pages.cpp — see huge_pages.h.
#include "huge_pages.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace inkfin {
namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb=1";

// "[madvise]" in the kernel's setting: huge pages only for memory that asks (which the tunable
// makes malloc do). "[always]" needs nothing from us, "[never]" would make the exec pointless.
bool huge_pages_on_request_only() {
    std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string text;
    std::getline(setting, text);
    return text.find("[madvise]") != std::string::npos;
}

}  // namespace

void reexec_with_huge_pages(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
    const char* current = std::getenv("GLIBC_TUNABLES");
    if (current && std::strstr(current, "glibc.malloc.hugetlb")) return;
    if (std::getenv("INKFIN_NO_HUGE_PAGES")) return;
    if (!huge_pages_on_request_only()) return;
    const std::string value = current && *current ? std::string(current) + ":" + kTunable : std::string(kTunable);
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);
    // Still here: the exec failed (no /proc, say). Carry on as we are, without the tunable.
    if (current) setenv("GLIBC_TUNABLES", current, 1);
    else unsetenv("GLIBC_TUNABLES");
#else
    (void)argv;
#endif
}

}  // namespace inkfin
