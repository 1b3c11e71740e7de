// Running an external program without a shell, with a time limit.
#pragma once

#include <string>
#include <vector>

namespace shadeproof::povray::detail {

struct ProcessResult {
  bool started = false;     // false: exec failed (start_error says why)
  std::string start_error;  // e.g. "No such file or directory"
  bool timed_out = false;   // killed at the time limit
  int exit_code = -1;       // when it exited normally
  int signal = 0;           // when a signal ended it
  double seconds = 0;       // wall-clock
};

// fork/exec argv (argv[0] looked up on PATH unless it has a '/') in `directory`, in its own
// process group, stdin from /dev/null, stdout and stderr into the given files. Waits at most
// timeout_seconds, then kills the whole group (SIGKILL) and reaps it.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& directory,
                          const std::string& stdout_path, const std::string& stderr_path,
                          double timeout_seconds);

}  // namespace shadeproof::povray::detail
