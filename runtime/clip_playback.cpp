#include "clip_playback.h"

#include <cmath>
#include <cstdio>

namespace inkfin {

ClipPlayback::ClipPlayback(const ModelInfo& model, int clip, double start_time, bool fixed_steps)
    : clips_(model.clips), fixed_steps_(fixed_steps) {
    set_clip(clip);
    time_ = start_time;
    wrap();
}

void ClipPlayback::wrap() {
    if (duration_ > 0.0) {
        time_ = std::fmod(time_, duration_);
        if (time_ < 0.0) time_ += duration_;
    } else {
        time_ = 0.0;
    }
    // What the command line can say exactly (--print-settings writes a float), so a printed
    // view draws this very pose.
    time_ = double(float(time_));
}

void ClipPlayback::advance(double now) {
    if (!started_) {
        started_ = true;
        last_now_ = now;
        return;  // the first frame shows the start time
    }
    const double elapsed = fixed_steps_ ? kClipFrameSeconds : now - last_now_;
    last_now_ = now;
    if (!playing()) return;
    time_ += elapsed;
    wrap();
}

void ClipPlayback::toggle(double now) {
    playing_ = !playing_;
    last_now_ = now;  // playing again goes on from here, not from when it paused
}

void ClipPlayback::step(int frames) {
    if (!animated() || frames == 0) return;
    playing_ = false;
    time_ += frames * kClipFrameSeconds;
    wrap();
}

void ClipPlayback::next_clip() {
    if (clips_.empty()) return;
    set_clip((clip_ + 1) % int(clips_.size()));
}

void ClipPlayback::set_time(double seconds) {
    if (!animated()) return;
    playing_ = false;
    time_ = seconds;
    wrap();
}

void ClipPlayback::set_clip(int clip) {
    clip_ = clip >= 0 && clip < int(clips_.size()) ? clip : -1;
    name_ = clip_ >= 0 ? clips_[size_t(clip_)].name : std::string();
    duration_ = clip_ >= 0 ? clips_[size_t(clip_)].duration : 0.0;
    time_ = 0.0;
}

std::string ClipPlayback::status() const {
    if (!animated()) return {};
    char text[160];
    std::snprintf(text, sizeof text, "%s %.2f / %.2f s%s", name_.c_str(), time_, duration_, playing() ? "" : ", paused");
    return text;
}

}  // namespace inkfin
