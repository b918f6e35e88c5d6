// huge_pages.cpp — see huge_pages.h.
#include "huge_pages.h"

#include <sys/stat.h>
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

// Whether any argument names a regular file of at least `bytes` (the mesh to bake or view; the
// command line is not parsed yet, so every argument is asked).
bool names_a_file_of_at_least(char** argv, off_t bytes) {
    if (!argv || !argv[0]) return false;
    for (char** arg = argv + 1; *arg; ++arg) {
        struct stat info;
        if (**arg != '-' && stat(*arg, &info) == 0 && S_ISREG(info.st_mode) && info.st_size >= bytes) return true;
    }
    return false;
}

}  // namespace

void reexec_with_huge_pages(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
    const char* current = std::getenv("GLIBC_TUNABLES");
    if (current && std::strstr(current, "glibc.malloc.hugetlb")) return;
    if (std::getenv("INKFIN_NO_HUGE_PAGES")) return;
    if (!huge_pages_on_request_only()) return;
    if (!names_a_file_of_at_least(argv, off_t(1) << 20)) return;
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
