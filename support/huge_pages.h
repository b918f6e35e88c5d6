// huge_pages.h — large allocations on transparent huge pages, for the programs (not the library).
#pragma once

namespace inkfin {

// On Linux with glibc, where transparent huge pages are enabled on request only ("madvise", the
// Debian default), re-executes the program once with GLIBC_TUNABLES=glibc.malloc.hugetlb=1, so
// that malloc asks for huge pages for its large blocks. Baking and uploading a big mesh touch
// hundreds of megabytes of fresh memory, and a page fault per 4 KiB dominated both (halved
// wall time on a 1.5M-triangle bake here). Does nothing when the tunable is already set (by us or
// by the user), when INKFIN_NO_HUGE_PAGES is set, when huge pages are off or always on, when
// the exec fails, and when no argument names a file of 1 MiB or more: a small mesh does not gain
// the 15 ms a second start of the program costs (measured: a 5,856-triangle bake took 54 ms
// with the exec, 40 ms without; from a 1.6 MB OBJ on, the exec pays for itself). Call it first
// thing in main(), before any thread or output.
void reexec_with_huge_pages(char** argv);

}  // namespace inkfin
