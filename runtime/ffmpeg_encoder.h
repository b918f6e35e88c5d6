// A video from raw frames: the ffmpeg program reads RGBA frames on a pipe and writes one file.
// inkview links no codec; a machine without ffmpeg gets an error naming the package.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace inkfin {

// The full path of an executable `name` on $PATH; empty when there is none.
std::string find_on_path(const std::string& name);

class FfmpegEncoder {
public:
    // Starts `ffmpeg` (a path) encoding width x height frames at `fps` into `file` as `format`
    // ("mp4": H.264, 4:2:0; "gif": one palette made from all frames). Errors name `subject`.
    FfmpegEncoder(const std::string& ffmpeg, const std::string& file, const std::string& format, int width,
                  int height, double fps, const std::string& subject);
    ~FfmpegEncoder();  // an encoder not finished is stopped (its file is the caller's to remove)
    FfmpegEncoder(const FfmpegEncoder&) = delete;
    FfmpegEncoder& operator=(const FfmpegEncoder&) = delete;

    // One frame, top row first. Throws Failure(kExitIo) when ffmpeg has stopped reading.
    void write_frame(const uint8_t* rgba, size_t bytes);
    // Ends the input and waits; throws Failure(kExitIo) unless ffmpeg exited 0.
    void finish();

private:
    std::string subject_;
    int pipe_ = -1;  // ffmpeg's standard input
    pid_t pid_ = -1;
    void (*previous_sigpipe_)(int) = SIG_ERR;  // restored by the destructor
};

}  // namespace inkfin
