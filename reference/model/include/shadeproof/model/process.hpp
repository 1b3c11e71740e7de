// Running an external program without a shell, with a time limit: the one process runner of
// the `cmd:` backend, the plot step, POV-Ray and (forked, without exec) Mesa.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace shadeproof::model {

struct ProcessResult {
  bool started = false;     // false: it could not be started (start_error says why)
  std::string start_error;  // e.g. "No such file or directory"
  bool timed_out = false;   // killed at the time limit
  int exit_code = -1;       // when it exited normally
  int signal = 0;           // when a signal ended it
  double seconds = 0;       // wall-clock
};

struct ProcessOptions {
  std::string directory;  // working directory; empty: ours
  std::string stdout_path = "/dev/null";
  std::string stderr_path = "/dev/null";
  double time_limit_seconds = 120.0;
};

// fork/exec `argv` (argv[0] looked up on PATH unless it has a '/') in its own process group,
// stdin from /dev/null, stdout and stderr into the given files (created 0600), the signals
// this process handles (interrupt.hpp) unblocked and back to their default action. Waits at most the time limit,
// then kills the whole group (SIGKILL) and reaps it. An interrupt of this process kills the
// group too (interrupt.hpp).
ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options);

// The same for work done in a forked copy of this process, without exec: the child runs
// work() and exits with its return value (70 if it throws). For work that must not share
// the caller's process: state a library fixes once per process (Mesa's Gallium driver), or
// code that may crash or hang (a driver, a user's shader). The child has only the calling
// thread: work() uses no thread pool of the parent.
ProcessResult run_forked(const std::function<int()>& work, const ProcessOptions& options);

}  // namespace shadeproof::model
