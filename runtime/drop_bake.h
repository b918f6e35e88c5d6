// A model dropped on the window (OBJ, PLY, OFF, STL, glTF, GLB): baked by inkbake, the one beside
// inkview (else the one on $PATH), into a cache folder under a name made from the source's bytes
// and the bake's settings, so a second drop of the same file shows at once; an .emesh is shown as
// it is. The bake is a child process: the window keeps drawing and answering meanwhile.
#pragma once

#include <sys/types.h>

#include <string>

namespace inkfin {

// INKFIN_CACHE_DIR, else $XDG_CACHE_HOME/inkfin, else $HOME/.cache/inkfin, else /tmp/inkfin-cache.
std::string bake_cache_dir();

class DropBake {
public:
    struct Result {
        enum Kind { nothing, ready, failed } kind = nothing;
        std::string path;     // ready: the .emesh to show
        std::string source;   // what was dropped
        std::string message;  // failed: why, one line
    };

    DropBake() = default;
    ~DropBake();  // a bake still running is stopped
    DropBake(const DropBake&) = delete;
    DropBake& operator=(const DropBake&) = delete;

    // Takes a dropped file: ready at once for an .emesh or a source baked before, else starts
    // inkbake (a drop while one runs replaces it). What happened comes from poll().
    void start(const std::string& source);
    // The outcome once there is one (then nothing until the next start()); never blocks.
    Result poll();
    bool busy() const { return pid_ > 0; }
    const std::string& source() const { return source_; }

private:
    void stop();
    Result pending_;      // an outcome known at start()
    std::string source_, output_, log_;
    pid_t pid_ = -1;
};

}  // namespace inkfin
