#include "frame_sequence.h"

#include "frame_names.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "emesh.h"
#include "ffmpeg_encoder.h"
#include "inkfin/failure.h"
#include "output_path.h"
#include "png_writer.h"

namespace inkfin {

void check_sequence_output(const std::string& output, int frame_count, int width, int height,
                           const std::vector<std::string>& inputs) {
    if (emesh::is_standard_output(output))
        throw Failure(kExitUsage, output, "a sequence of frames cannot go to standard output; name a pattern or a video");
    if (is_video_name(output)) {
        if (const emesh::OutputRefusal refusal = emesh::check_output(output, inputs, video_extensions()))
            throw Failure(ExitCode(refusal.exit_code()), output, refusal.message);
        if (find_on_path("ffmpeg").empty())
            throw Failure(kExitUsage, output,
                          "ffmpeg is not installed (Debian package ffmpeg); inkview encodes .mp4 and .gif with it, "
                          "or write numbered PNGs (-o spin_%03d.png)");
        if (has_extension(output, ".mp4") && (width % 2 || height % 2))
            throw Failure(kExitUsage, output, "an .mp4 (H.264, 4:2:0) needs an even width and height, got " +
                                                  std::to_string(width) + "x" + std::to_string(height));
        return;
    }
    if (!has_extension(output, ".png"))
        throw Failure(kExitUsage, output, "-o for " + std::to_string(frame_count) +
                                              " frames must be numbered PNGs (spin_%03d.png) or a video (.mp4, .gif)");
    if (const std::string problem = frame_number_problem(output); !problem.empty())
        throw Failure(kExitUsage, output,
                      "-o for " + std::to_string(frame_count) + " frames: " + problem +
                          (has_frame_number(output) ? "" : " (name them like spin_%03d.png, or write a .mp4 or .gif)"));
    std::vector<std::string> names;
    for (int i = 0; i < frame_count; ++i) {
        names.push_back(numbered_name(output, i));
        check_image_output(names.back(), inputs);
    }
}

namespace {

// mkstemp makes 0600; a frame is a picture like any other: 0666 less the umask.
void fchmod_like_a_new_file(const std::string& path) {
    const mode_t mask = umask(0);
    umask(mask);
    chmod(path.c_str(), 0666 & ~mask);
}

}  // namespace

struct FrameSequence::Video {
    std::string temporary;  // ffmpeg's output, moved into place at commit()
    std::unique_ptr<FfmpegEncoder> encoder;
    ~Video() {
        encoder.reset();
        if (!temporary.empty()) unlink(temporary.c_str());
    }
};

FrameSequence::FrameSequence(const std::string& output, int frame_count, int width, int height, double fps)
    : output_(output), frame_count_(frame_count) {
    if (!is_video_name(output)) return;
    video_ = std::make_unique<Video>();
    const char* tmp = std::getenv("TMPDIR");
    std::string name = std::string(tmp && *tmp ? tmp : "/tmp") + "/inkview-video-XXXXXX";
    const int fd = mkstemp(name.data());
    if (fd < 0) throw Failure(kExitIo, output, std::string("cannot make a temporary file for ffmpeg: ") + std::strerror(errno));
    close(fd);
    video_->temporary = name;
    video_->encoder = std::make_unique<FfmpegEncoder>(find_on_path("ffmpeg"), name,
                                                      has_extension(output, ".gif") ? "gif" : "mp4", width, height,
                                                      fps, output);
}

FrameSequence::~FrameSequence() {
    for (const Written& w : frames_) unlink(w.temporary.c_str());
}

void FrameSequence::add(const Image& frame) {
    ++added_;
    if (video_) {
        video_->encoder->write_frame(frame.rgba.data(), frame.rgba.size());
        return;
    }
    const std::string name = numbered_name(output_, added_ - 1);
    const std::vector<uint8_t> png = encode_png(frame, name);
    // Beside the file it replaces (a symlink's target), so the rename at commit() is atomic.
    Written w;
    if (emesh::Error e = emesh::resolve_symlinks(name, w.destination)) throw Failure(kExitIo, name, e.message);
    const size_t slash = w.destination.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : w.destination.substr(0, slash == 0 ? 1 : slash);
    w.temporary = (dir == "/" ? "" : dir) + "/.inkview-frame.XXXXXX";
    const int fd = mkstemp(w.temporary.data());
    if (fd < 0) throw Failure(kExitIo, name, "cannot create a temporary file in '" + dir + "': " + std::strerror(errno));
    frames_.push_back(w);  // removed by the destructor from here on
    const emesh::Error written = emesh::write_all(fd, png.data(), png.size(), 0);
    const bool synced = !written && fsync(fd) == 0;
    close(fd);
    if (written) throw Failure(kExitIo, name, written.message);
    if (!synced) throw Failure(kExitIo, name, std::string("cannot write it: ") + std::strerror(errno));
    fchmod_like_a_new_file(w.temporary);
}

void FrameSequence::commit() {
    if (added_ != frame_count_)
        throw InternalError("frame sequence: " + std::to_string(added_) + " of " + std::to_string(frame_count_) + " frames");
    if (!video_) {
        for (size_t i = 0; i < frames_.size(); ++i) {
            if (rename(frames_[i].temporary.c_str(), frames_[i].destination.c_str()) != 0)
                throw Failure(kExitIo, numbered_name(output_, int(i)), std::string("cannot rename it into place: ") + std::strerror(errno));
            frames_[i].temporary.clear();
        }
        frames_.clear();
        return;
    }
    video_->encoder->finish();
    // The finished video replaces the destination the way every output is replaced (atomically,
    // through a symlink, keeping the permission bits): copied from the temporary.
    const int in = open(video_->temporary.c_str(), O_RDONLY | O_CLOEXEC);
    if (in < 0) throw Failure(kExitIo, output_, std::string("cannot read ffmpeg's output: ") + std::strerror(errno));
    const emesh::Error e = emesh::write_output(output_, [&](int fd) -> emesh::Error {
        std::vector<uint8_t> buffer(1 << 20);
        while (true) {
            const ssize_t n = read(in, buffer.data(), buffer.size());
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) return {emesh::ErrorCode::io, std::string("reading ffmpeg's output: ") + std::strerror(errno)};
            if (n == 0) return {};
            if (emesh::Error w = emesh::write_stream(fd, buffer.data(), size_t(n))) return w;
        }
    });
    close(in);
    if (e) throw Failure(kExitIo, output_, e.message);
}

}  // namespace inkfin
