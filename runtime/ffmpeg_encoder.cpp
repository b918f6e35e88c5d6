#include "ffmpeg_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "child_process.h"
#include "inkfin/failure.h"

namespace inkfin {

std::string find_on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    if (!path) return "";
    std::string dirs = path;
    size_t start = 0;
    while (start <= dirs.size()) {
        const size_t colon = dirs.find(':', start);
        std::string dir = dirs.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
        if (dir.empty()) dir = ".";
        const std::string candidate = dir + "/" + name;
        struct stat st;
        if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(candidate.c_str(), X_OK) == 0)
            return candidate;
        if (colon == std::string::npos) break;
        start = colon + 1;
    }
    return "";
}

FfmpegEncoder::FfmpegEncoder(const std::string& ffmpeg, const std::string& file, const std::string& format,
                             int width, int height, double fps, const std::string& subject)
    : subject_(subject) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.6g", fps);
    std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                     "-pixel_format", "rgba", "-video_size", size, "-framerate", rate, "-i", "pipe:0"};
    if (format == "mp4") {
        args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", "-movflags", "+faststart", "-f", "mp4"});
    } else {
        // One palette from every frame, so the ink stays black and the paper its colour throughout.
        args.insert(args.end(), {"-filter_complex", "[0:v]split[a][b];[a]palettegen[p];[b][p]paletteuse", "-loop", "0",
                                 "-f", "gif"});
    }
    args.push_back(file);

    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw Failure(kExitIo, subject_, std::string("cannot make a pipe to ffmpeg: ") + std::strerror(errno));
    int error = 0;
    pid_ = spawn_quiet(args, fds[0], "", error);  // ffmpeg's messages go to our standard error
    close(fds[0]);
    if (pid_ < 0) {
        close(fds[1]);
        throw Failure(kExitIo, subject_, "cannot start " + ffmpeg + ": " + std::strerror(error));
    }
    pipe_ = fds[1];
    // A write to a pipe whose reader died raises SIGPIPE; an error return is what we handle. The
    // program's own disposition comes back when the encoder goes.
    previous_sigpipe_ = signal(SIGPIPE, SIG_IGN);
}

FfmpegEncoder::~FfmpegEncoder() {
    if (pipe_ >= 0) close(pipe_);
    if (pid_ > 0) stop_child(pid_);
    if (previous_sigpipe_ != SIG_ERR) signal(SIGPIPE, previous_sigpipe_);
}

void FfmpegEncoder::write_frame(const uint8_t* rgba, size_t bytes) {
    size_t done = 0;
    while (done < bytes) {
        const ssize_t n = write(pipe_, rgba + done, bytes - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw Failure(kExitIo, subject_, "ffmpeg stopped reading frames (its message is above)");
        done += size_t(n);
    }
}

void FfmpegEncoder::finish() {
    close(pipe_);
    pipe_ = -1;
    const int status = wait_for(pid_);
    pid_ = -1;
    if (status < 0) throw Failure(kExitIo, subject_, std::string("waiting for ffmpeg: ") + std::strerror(errno));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw Failure(kExitIo, subject_,
                      WIFEXITED(status) ? "ffmpeg failed (exit " + std::to_string(WEXITSTATUS(status)) + "; its message is above)"
                                        : std::string("ffmpeg was stopped by a signal"));
}

}  // namespace inkfin
