// progress.h — a one-line progress bar for long runs (a bake, a turntable), shown only on a terminal.
#pragma once

#include <chrono>

namespace inkfin {

class Progress {
public:
    // Shows nothing unless `enabled` and stderr is a terminal; stays quiet in pipes and CI.
    explicit Progress(bool enabled);
    ~Progress();
    void update(const char* stage, double fraction);
    void finish();

private:
    bool active_ = false;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace inkfin
