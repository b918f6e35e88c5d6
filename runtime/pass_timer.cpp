#include "pass_timer.h"

#include <cstdint>

namespace inkfin {

void PassTimer::begin(const char* pass) {
    if (pending_.size() == pool_.size()) {
        GLuint name = 0;
        glCreateQueries(GL_TIME_ELAPSED, 1, &name);
        pool_.emplace_back(name);
    }
    const GLuint query = pool_[pending_.size()].get();
    pending_.push_back({pass, query});
    glBeginQuery(GL_TIME_ELAPSED, query);
}

void PassTimer::end() { glEndQuery(GL_TIME_ELAPSED); }

void PassTimer::finish_frame() {
    if (pending_.empty()) return;  // nothing timed (off, or a frame that drew nothing)
    last_.clear();
    for (const Pending& p : pending_) {
        GLuint64 nanoseconds = 0;
        glGetQueryObjectui64v(p.query, GL_QUERY_RESULT, &nanoseconds);  // waits for the answer
        // A pass drawn twice in a frame (never today) would show as two rows.
        last_.push_back({p.pass, double(nanoseconds) * 1e-6});
    }
    pending_.clear();
}

}  // namespace inkfin
