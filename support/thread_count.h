// thread_count.h — how many threads a program of the tree may use: INKFIN_THREADS when it is set
// (1 turns threading off, and a bake's bytes never depend on it), else the machine's cores.
// One reading of the variable for inkbake, its writer and inkview's hash check.
#pragma once

namespace emesh {

// INKFIN_THREADS when set to a whole number >= 1, else the cores; never 0, never above `cap`.
unsigned thread_count(unsigned cap);

}  // namespace emesh
