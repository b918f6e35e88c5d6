// parallel.h — how inkbake uses more than one core (the OBJ parser, the bake). Both helpers
// split work into pieces with disjoint outputs, so a bake's bytes never depend on how many
// threads ran it.
#pragma once

#include <cstddef>
#include <functional>

namespace inkbake {

// Threads the bake may use: INKFIN_THREADS when set (1 turns threading off), else the machine's
// cores, at most 16.
unsigned bake_threads();

// Runs `first` on this thread and `second` on another (or both here when bake_threads() is 1),
// and returns when both are done. An exception from either is rethrown here.
void run_concurrently(const std::function<void()>& first, const std::function<void()>& second);

// Calls `work(begin, end)` on contiguous chunks covering [0, count), one per thread, none
// smaller than `min_chunk` (small counts run on this thread alone).
void parallel_chunks(size_t count, size_t min_chunk, const std::function<void(size_t begin, size_t end)>& work);

}  // namespace inkbake
