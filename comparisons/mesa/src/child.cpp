// run_in_child: fork, work, _exit; the parent polls with a deadline and kills at it.
#include "child.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace shadeproof::mesa::detail {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

ChildResult run_in_child(const std::function<int()>& work,
                         const std::vector<std::pair<std::string, std::string>>& environment,
                         const std::string& directory, double timeout_seconds) {
  ChildResult result;
  const std::string err_path = directory + "/stderr.txt";
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = fork();
  if (pid < 0) {
    result.start_error = std::strerror(errno);
    return result;
  }
  if (pid == 0) {
    setpgid(0, 0);
    const int in = open("/dev/null", O_RDONLY);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (in >= 0) dup2(in, 0);
    if (err >= 0) {
      dup2(err, 1);
      dup2(err, 2);
    }
    for (const auto& [name, value] : environment) setenv(name.c_str(), value.c_str(), 1);
    int code = 70;
    try {
      code = work();
    } catch (...) {
      code = 70;
    }
    std::fflush(nullptr);
    _exit(code);
  }
  setpgid(pid, pid);
  result.started = true;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  int status = 0;
  auto sleep = std::chrono::microseconds(200);
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(-pid, SIGKILL);
      kill(pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      result.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(sleep);
    sleep = std::min(sleep * 2, std::chrono::microseconds(20000));
  }
  if (!result.timed_out) {
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  }
  result.stderr_text = read_all(err_path);
  return result;
}

}  // namespace shadeproof::mesa::detail
