// The two ways inkview runs. Both throw Failure; main() turns it into the error line.
#pragma once

#include <chrono>

#include "options.h"

namespace inkfin {

using Clock = std::chrono::steady_clock;

// Renders one frame into options.output (and benchmarks with --bench). Returns the exit code.
int run_headless(const Options& options, Clock::time_point start);
// Opens the window and runs until closed or until --frames frames are drawn.
int run_window(const Options& options, Clock::time_point start);

}  // namespace inkfin
