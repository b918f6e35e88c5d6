// The window's clock for an animated file's clip: playing in real time by default (looping over
// the clip's duration), paused by Space, stepped a frame at a time, the next clip by K. GL-free
// and unit-tested (logic_test.cpp); window_app.cpp feeds it the time and reads the clip time.
// A test run (--frames, INKFIN_TEST_KEYS) steps 1/30 s per drawn frame instead of the wall
// clock, so its pictures repeat.
#pragma once

#include <string>
#include <vector>

#include "inkfin/render.h"

namespace inkfin {

constexpr double kClipFrameSeconds = 1.0 / 30.0;  // a frame step, and a test run's frame

class ClipPlayback {
public:
    // `clip` as choose_clip() gave it (-1: a still file, which never plays).
    ClipPlayback(const ModelInfo& model, int clip, double start_time, bool fixed_steps);
    bool animated() const { return clip_ >= 0; }
    bool playing() const { return playing_ && animated(); }
    int clip() const { return clip_; }
    double time() const { return time_; }
    const std::string& clip_name() const { return name_; }
    double duration() const { return duration_; }

    // A drawn frame `now` seconds (a monotonic clock) into the run: a playing clip moves on.
    void advance(double now);
    void toggle(double now);              // Space
    void step(int frames);                // ; and ': pauses, then a frame back or forward
    void next_clip();                     // K: the next clip, from its start
    void set_time(double seconds);        // the panel's scrubbing: pauses there
    void set_clip(int clip);              // the panel's choice: from its start, playing on
    // For the title: "Walk 0.53 / 1.00 s" (", paused" when so); "" for a still file.
    std::string status() const;

private:
    void wrap();
    std::vector<ModelInfo::Clip> clips_;
    int clip_ = -1;
    std::string name_;
    double duration_ = 0.0;
    double time_ = 0.0;
    bool playing_ = true;
    bool fixed_steps_ = false;
    bool started_ = false;
    double last_now_ = 0.0;
};

}  // namespace inkfin
