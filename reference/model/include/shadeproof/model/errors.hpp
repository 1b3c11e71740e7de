// Errors of the input layer. Hot loops never throw; loaders and I/O throw these, and the CLI
// turns them into one line on stderr and an exit code (README.md's exit codes,
// comparisons/cli/main.cpp).
#pragma once

#include <stdexcept>
#include <string>

namespace shadeproof::model {

// Exit codes shared by every subcommand.
enum ExitCode : int {
  kExitOk = 0,
  kExitFail = 1,           // a comparison or gate failed
  kExitBadInput = 2,       // bad usage, unreadable or invalid input
  kExitUnavailable = 3,    // a required backend is not installed
  kExitNotExpressible = 4  // the scene needs what this backend cannot do
};

// A refused input: `file` the scene or OBJ file, `where` the JSON pointer (e.g.
// "/objects/2/material") or "line 17" for an OBJ, `problem` what is wrong.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string where, std::string problem)
      : std::runtime_error(file + ": " + (where.empty() ? std::string() : where + ": ") +
                           problem),
        file_(std::move(file)),
        where_(std::move(where)),
        problem_(std::move(problem)) {}
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, where_, problem_;
};

// A file that could not be read or written.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The scene needs a feature this backend cannot express (exit code 4).
class NotExpressible : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A backend that is not installed or cannot start (exit code 3): the result is
// "unavailable", never a pass.
class BackendUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace shadeproof::model
