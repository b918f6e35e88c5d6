// progress.cpp — draws "[#####.....]  50% edges" on stderr, and erases it when done.
#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace inkfin {

Progress::Progress(bool enabled) : active_(enabled && isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

void Progress::update(const char* stage, double fraction) {
    if (!active_) return;
    // Short bakes finish before a bar would help; start drawing after a quarter second.
    if (!drawn_ && std::chrono::steady_clock::now() - start_ < std::chrono::milliseconds(250)) return;
    constexpr int kWidth = 30;
    const int filled = int(fraction * kWidth + 0.5);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    fprintf(stderr, "\r[%s] %3d%% %-12s", bar, int(fraction * 100 + 0.5), stage);
    fflush(stderr);
    drawn_ = true;
}

void Progress::finish() {
    if (!drawn_) return;
    fprintf(stderr, "\r%60s\r", "");
    fflush(stderr);
    drawn_ = false;
}

}  // namespace inkfin
