// Running a user's renderer: model::run_process (no shell, a time limit), stderr captured.
#include "shadeproof/harness/command_backend.hpp"

#include "shadeproof/model/errors.hpp"

#include "shadeproof/model/interrupt.hpp"
#include "shadeproof/model/process.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace shadeproof::harness {
namespace {

constexpr std::size_t kMaxStderr = 4000;  // enough for a message, not a log

std::string read_and_remove(const std::string& path) {
  std::string text;
  if (FILE* file = std::fopen(path.c_str(), "rb")) {
    char buffer[1024];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
      if (text.size() < kMaxStderr) text.append(buffer, n);
    }
    std::fclose(file);
  }
  std::remove(path.c_str());
  if (text.size() > kMaxStderr) text = text.substr(0, kMaxStderr) + "…";
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

}  // namespace

std::vector<std::string> split_command(const std::string& command) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (std::size_t i = 0; i < command.size(); ++i) {
    const char c = command[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(std::move(word));
      word.clear();
      in_word = false;
    } else if (c == '\'') {
      const auto close = command.find('\'', i + 1);
      if (close == std::string::npos) {
        throw model::InputError("--backend", command, "unterminated ' quote");
      }
      word += command.substr(i + 1, close - i - 1);
      i = close;
      in_word = true;
    } else if (c == '"') {
      std::size_t j = i + 1;
      for (; j < command.size() && command[j] != '"'; ++j) {
        if (command[j] == '\\' && j + 1 < command.size() &&
            (command[j + 1] == '"' || command[j + 1] == '\\')) {
          ++j;
        }
        word += command[j];
      }
      if (j >= command.size()) throw model::InputError("--backend", command, "unterminated \" quote");
      i = j;
      in_word = true;
    } else if (c == '\\' && i + 1 < command.size()) {
      word += command[++i];
      in_word = true;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(std::move(word));
  if (words.empty()) throw model::InputError("--backend", command, "empty command");
  return words;
}

std::vector<std::string> substitute(const std::vector<std::string>& words,
                                    const std::string& scene, const std::string& out) {
  std::vector<std::string> result;
  for (std::string word : words) {
    for (const auto& [key, value] : {std::pair{std::string("{scene}"), scene},
                                     std::pair{std::string("{out}"), out}}) {
      for (auto at = word.find(key); at != std::string::npos; at = word.find(key, at + value.size())) {
        word.replace(at, key.size(), value);
      }
    }
    result.push_back(std::move(word));
  }
  return result;
}

bool program_startable(const std::string& program, std::string* why) {
  namespace fs = std::filesystem;
  auto usable = [&](const fs::path& path, bool explain) {
    std::error_code error;
    const bool regular = fs::is_regular_file(path, error);
    if (regular && access(path.c_str(), X_OK) == 0) return true;
    if (explain && why) {
      *why = path.string() + ": " +
             (!fs::exists(path, error) ? "no such file"
              : !regular               ? "not a regular file"
                                       : "not executable");
    }
    return false;
  };
  if (program.find('/') != std::string::npos) return usable(program, true);
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  for (std::size_t begin = 0; begin <= dirs.size();) {
    std::size_t end = dirs.find(':', begin);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(begin, end - begin);
    if (usable(fs::path(dir.empty() ? "." : dir) / program, false)) return true;
    begin = end + 1;
  }
  if (why) *why = program + ": not found in PATH (or not executable there)";
  return false;
}

CommandResult run_command(const std::vector<std::string>& argv, double time_limit_seconds) {
  CommandResult result;
  const char* root = std::getenv("TMPDIR");
  std::string stderr_path = std::string(root && *root ? root : "/tmp") +
                            "/shadeproof-cmd-stderr-XXXXXX";
  const int stderr_fd = mkstemp(stderr_path.data());
  if (stderr_fd < 0) {
    result.error = stderr_path + ": cannot create a file for stderr: " + std::strerror(errno);
    return result;
  }
  close(stderr_fd);
  const model::TemporaryPath interrupted(stderr_path);  // removed if the run is interrupted

  model::ProcessOptions options;
  options.stderr_path = stderr_path;
  options.time_limit_seconds = time_limit_seconds;
  const model::ProcessResult run = model::run_process(argv, options);
  result.started = run.started;
  if (!run.started) result.error = "cannot start " + argv[0] + ": " + run.start_error;
  result.timed_out = run.timed_out;
  result.exit_code = run.exit_code;
  result.signal = run.signal;
  result.seconds = run.seconds;
  result.stderr_text = read_and_remove(stderr_path);
  return result;
}

}  // namespace shadeproof::harness
