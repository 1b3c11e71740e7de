// Running a user's renderer: posix_spawn (no shell), a time limit, stderr captured.
#include "shadeproof/harness/command_backend.hpp"

#include "shadeproof/model/errors.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

extern char** environ;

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
  char stderr_path[] = "/tmp/shadeproof-cmd-stderr-XXXXXX";
  const int stderr_fd = mkstemp(stderr_path);
  if (stderr_fd < 0) {
    result.error = std::string("cannot create a file for stderr: ") + std::strerror(errno);
    return result;
  }

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, stderr_fd, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);  // its own group: the time limit kills it all

  std::vector<char*> args;
  for (const std::string& word : argv) args.push_back(const_cast<char*>(word.c_str()));
  args.push_back(nullptr);

  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  close(stderr_fd);
  if (spawned != 0) {
    result.error = "cannot start " + argv[0] + ": " + std::strerror(spawned);
    read_and_remove(stderr_path);
    return result;
  }
  result.started = true;

  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > time_limit_seconds) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      result.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(elapsed < 1.0 ? 2 : 20));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.stderr_text = read_and_remove(stderr_path);
  return result;
}

}  // namespace shadeproof::harness
