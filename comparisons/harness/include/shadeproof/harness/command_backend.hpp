// The cmd backend: a user's own renderer, run as a program that reads a scene file and writes
// a float32 OpenEXR. No shell is involved: the template is split into words here.
#pragma once

#include <string>
#include <vector>

namespace shadeproof::harness {

// Splits a command template into argv like a POSIX shell splits words, without expanding
// anything: blanks separate words; '…' is literal; "…" is literal except \" and \\; a
// backslash outside quotes escapes the next character. Throws model::InputError
// ("--backend", command, problem) on an unterminated quote or an empty command.
std::vector<std::string> split_command(const std::string& command);

// Each {scene} and {out} in every word replaced by the given paths.
std::vector<std::string> substitute(const std::vector<std::string>& words,
                                    const std::string& scene, const std::string& out);

// Whether `program` can be started as run_command starts it: a name with a '/' is that file,
// any other is looked up in PATH; it must be a regular file this process may execute.
// False with the reason in *why (the path and the problem) otherwise.
bool program_startable(const std::string& program, std::string* why);

struct CommandResult {
  bool started = false;     // false: the program could not be started (`error` says why)
  bool timed_out = false;   // killed (with its process group) at the time limit
  int exit_code = -1;       // when it exited; -1 when killed by a signal
  int signal = 0;
  std::string error;        // why it could not start
  std::string stderr_text;  // what it wrote on stderr (stdout is discarded), truncated
  double seconds = 0.0;     // wall clock
};

// Runs argv[0] (looked up in PATH) with stdin from /dev/null, stdout discarded and stderr
// captured, in its own process group; kills the group after `time_limit_seconds`.
CommandResult run_command(const std::vector<std::string>& argv, double time_limit_seconds);

}  // namespace shadeproof::harness
