// The GPU time of each pass of a frame, for the window's panel: a GL_TIME_ELAPSED query around
// each pass, read back once the frame is done (the window waits for every frame anyway, so the
// answers are ready and reading them costs no stall of its own). Off unless asked for: a
// program embedding the renderer pays nothing.
#pragma once

#include <string>
#include <vector>

#include "gl_objects.h"

namespace inkfin {

struct PassTime {
    std::string pass;   // "fill", "outline", ... as --passes names them; "simplify" for the blend
    double ms = 0.0;
};

class PassTimer {
public:
    void enable(bool on) { enabled_ = on; }
    bool enabled() const { return enabled_; }
    // At the start of a frame: forgets what a frame that failed midway left unfinished.
    void start_frame() { pending_.clear(); }
    // Around one pass of the frame being drawn (not nested: GL times one query at a time).
    void begin(const char* pass);
    void end();
    // Collects the frame's answers (waiting for them) and starts the next frame's list.
    void finish_frame();
    // The last finished frame's passes, in drawing order.
    const std::vector<PassTime>& last_frame() const { return last_; }

private:
    struct Pending {
        const char* pass;
        GLuint query;
    };
    bool enabled_ = false;
    std::vector<GlQuery> pool_;     // reused from frame to frame
    std::vector<Pending> pending_;  // this frame's, in order
    std::vector<PassTime> last_;
};

// A pass timed from here to the end of the scope (nothing when the timer is off).
class TimedPass {
public:
    // A null `pass`: nothing to time (a step that does nothing for this mesh).
    TimedPass(PassTimer& timer, const char* pass) : timer_(timer.enabled() && pass ? &timer : nullptr) {
        if (timer_) timer_->begin(pass);
    }
    ~TimedPass() {
        if (timer_) timer_->end();
    }
    TimedPass(const TimedPass&) = delete;
    TimedPass& operator=(const TimedPass&) = delete;

private:
    PassTimer* timer_;
};

}  // namespace inkfin
