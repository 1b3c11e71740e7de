// Running a piece of work in a forked child process with a time limit: Mesa chooses its
// Gallium driver once per process, and a driver or shader crash must not end the caller.
#pragma once

#include <functional>
#include <string>

namespace shadeproof::mesa::detail {

struct ChildResult {
  bool started = false;
  std::string start_error;
  bool timed_out = false;
  int exit_code = -1;  // when it exited
  int signal = 0;      // when a signal ended it
  std::string stderr_text;  // what the child (and Mesa in it) wrote to stderr
};

// Forks; the child sets `environment` (NAME=VALUE pairs), redirects stderr to a file in
// `directory`, runs work() and _exits with its return value (70 if it throws). The parent
// waits at most timeout_seconds, then kills the child and reaps it.
ChildResult run_in_child(const std::function<int()>& work,
                         const std::vector<std::pair<std::string, std::string>>& environment,
                         const std::string& directory, double timeout_seconds);

}  // namespace shadeproof::mesa::detail
