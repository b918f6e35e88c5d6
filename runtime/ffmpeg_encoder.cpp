#include "ffmpeg_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "inkfin/failure.h"

extern char** environ;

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
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw Failure(kExitIo, subject_, std::string("cannot make a pipe to ffmpeg: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addclosefrom_np(&actions, 3);  // ffmpeg gets its pipe and nothing else of ours
    const int spawned = posix_spawn(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[0]);
    if (spawned != 0) {
        close(fds[1]);
        pid_ = -1;
        throw Failure(kExitIo, subject_, "cannot start " + ffmpeg + ": " + std::strerror(spawned));
    }
    pipe_ = fds[1];
    // A write to a pipe whose reader died raises SIGPIPE; an error return is what we handle. The
    // program's own disposition comes back when the encoder goes.
    previous_sigpipe_ = signal(SIGPIPE, SIG_IGN);
}

FfmpegEncoder::~FfmpegEncoder() {
    if (pipe_ >= 0) close(pipe_);
    if (pid_ > 0) {
        kill(pid_, SIGTERM);
        int status = 0;
        while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
    }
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
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0) {
        if (errno != EINTR) throw Failure(kExitIo, subject_, std::string("waiting for ffmpeg: ") + std::strerror(errno));
    }
    pid_ = -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw Failure(kExitIo, subject_,
                      WIFEXITED(status) ? "ffmpeg failed (exit " + std::to_string(WEXITSTATUS(status)) + "; its message is above)"
                                        : std::string("ffmpeg was stopped by a signal"));
}

}  // namespace inkfin
