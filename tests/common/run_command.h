// run_command.h — runs one of the built programs and captures what it says, for CLI tests.
#pragma once

#include <string>
#include <vector>

namespace inkfin_test {

struct CommandResult {
    int exit_code = -1;   // the program's exit status; -1 when it died from a signal
    int signal = 0;       // the signal that ended it (a crash), or 0
    std::string out, err;
};

// Runs argv[0] (a path) with the arguments, no shell involved, stdin from /dev/null.
CommandResult run_command(const std::vector<std::string>& argv);

// <build dir>/bin/<name>
std::string program(const std::string& name);

// A fresh empty directory under the test temp dir, unique per call.
std::string fresh_dir(const std::string& hint);

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& bytes);
bool file_exists(const std::string& path);
// Names of the entries in `dir` (no . and ..), sorted.
std::vector<std::string> list_dir(const std::string& dir);

}  // namespace inkfin_test
