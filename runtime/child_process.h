// The programs inkview runs (ffmpeg for a video, inkbake for a dropped model): started with
// nothing of inkview's but what is handed to them, and stopped or waited for.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace inkfin {

// Starts argv[0] (a path) with standard input from `stdin_fd` (-1: /dev/null), standard output to
// /dev/null, standard error to `stderr_path` (empty: inkview's), and no other descriptor of
// inkview's (the display's socket, the GPU, the mapped model). Returns the pid; -1 with `error`
// set to the reason when it cannot start.
pid_t spawn_quiet(const std::vector<std::string>& argv, int stdin_fd, const std::string& stderr_path, int& error);
// Waits for `pid` (EINTR retried) and returns its wait status; -1 when there is none to wait for.
int wait_for(pid_t pid);
// SIGTERM, then waits.
void stop_child(pid_t pid);

}  // namespace inkfin
