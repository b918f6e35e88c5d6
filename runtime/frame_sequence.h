// Where a multi-frame run's pictures go (inkview --headless --turntable N -o ...): numbered PNGs
// named by a printf-style pattern ("spin_%03d.png"), or one video (".mp4", ".gif") encoded by the
// ffmpeg program. Nothing reaches a destination until every frame is in: each PNG is written to a
// temporary beside its destination as it is drawn, and commit() renames them all into place (a
// rename needs no space, so a full disk stops the run before any frame is replaced); a video is
// encoded into a temporary file that commit() moves into place. Dropped without commit(), a
// sequence removes its temporaries and leaves every destination as it was.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "frame_names.h"
#include "image.h"

namespace inkfin {

// Checks, before any GL, that the sequence can be written: every frame's name (an input is never
// overwritten, no folder or device, a .png name), or the video's name, an ffmpeg on the PATH and,
// for .mp4 (H.264 in 4:2:0), an even width and height. Throws Failure naming the output.
void check_sequence_output(const std::string& output, int frame_count, int width, int height,
                           const std::vector<std::string>& inputs);

class FrameSequence {
public:
    // Starts the encoder for a video (ffmpeg reads raw RGBA frames from a pipe) at `fps`.
    FrameSequence(const std::string& output, int frame_count, int width, int height, double fps);
    ~FrameSequence();
    FrameSequence(const FrameSequence&) = delete;
    FrameSequence& operator=(const FrameSequence&) = delete;

    void add(const Image& frame);  // in order; `frame` is width x height
    // Writes every PNG, or finishes the video and moves it into place. Throws Failure(kExitIo).
    void commit();

private:
    struct Video;
    std::string output_;
    int frame_count_;
    int added_ = 0;
    struct Written {
        std::string temporary, destination;  // the destination a symlink's target
    };
    std::vector<Written> frames_;  // the PNGs drawn so far, renamed into place at commit()
    std::unique_ptr<Video> video_;
};

}  // namespace inkfin
