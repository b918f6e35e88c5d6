// output_path.h — what inkbake, inkview and `emesh export` may write to: the one check all three
// run on their output name before any heavy work, and the writer that honours "-".
//
// The rules (README.md, "Where outputs go"):
// - an output that is the same file as an input (same device and inode: through symlinks and
//   hard links too) is refused: writing it would destroy the input;
// - an existing output that is not a regular file (directory, device, FIFO, socket) is refused
//   without being opened, so a FIFO never blocks and /dev/null is never replaced;
// - a symlink is written through: the new file replaces the link's target and the link stays;
//   a symlink whose target does not exist is refused (as `cp` does);
// - a file the user may not write (a read-only file, for anyone but root) is refused; a file
//   that is replaced keeps its permission bits (and its owner where the system allows);
// - the name must end in one of the extensions the program writes (any letter case);
// - "-" is standard output, where the program allows it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "emesh.h"

namespace emesh {

struct OutputRefusal {
    enum Kind { none, usage, io } kind = none;  // usage: exit 1, io: exit 2 in all three programs
    std::string message;                        // one line, without the output's name
    explicit operator bool() const { return kind != none; }
    // The exit code every program gives it (the contract's 1 usage, 2 I/O).
    int exit_code() const { return kind == usage ? 1 : 2; }
};

// "-" names standard output.
bool is_standard_output(const std::string& path);

// Whether `path` may be written by a program that reads `inputs` and writes files ending in one
// of `extensions` (lower case, with the dot: ".png"). Only lstat/stat/access: nothing is opened.
// For "-" only the inputs are checked (standard output redirected onto an input is refused).
OutputRefusal check_output(const std::string& path, const std::vector<std::string>& inputs,
                           const std::vector<std::string>& extensions);

// "a.png, a.jpg" style list of `extensions`, for messages and --help.
std::string extension_list(const std::vector<std::string>& extensions);

// The name a write to `path` replaces: `path` itself, or the final target when `path` is a
// symlink (relative links resolved against their own folder). Fails on a loop.
Error resolve_symlinks(const std::string& path, std::string& target);

// Writes to standard output for "-", else write_atomically(path). `write_contents` must write
// at the descriptor's current position (write_stream), since standard output may be a pipe.
Error write_output(const std::string& path, const std::function<Error(int fd)>& write_contents);

// write() until done, at the current position (EINTR retried); io error with the reason.
Error write_stream(int fd, const void* data, size_t size);

}  // namespace emesh
