// run_process: fork, exec without a shell, poll with a deadline, kill the process group.
#include "process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

namespace shadeproof::povray::detail {
namespace {

// In the child, between fork and exec: only async-signal-safe calls. A failure is reported
// through the close-on-exec pipe as errno, then _exit.
[[noreturn]] void child(const std::vector<char*>& argv, const std::string& directory,
                        const std::string& out_path, const std::string& err_path,
                        int report_fd) {
  setpgid(0, 0);
  int error = 0;
  const int in = open("/dev/null", O_RDONLY);
  const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (in < 0 || out < 0 || err < 0 || dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0 ||
      chdir(directory.c_str()) != 0) {
    error = errno;
  } else {
    execvp(argv[0], argv.data());
    error = errno;
  }
  (void)!write(report_fd, &error, sizeof error);
  _exit(127);
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& args, const std::string& directory,
                          const std::string& stdout_path, const std::string& stderr_path,
                          double timeout_seconds) {
  ProcessResult result;
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) {
    result.start_error = std::strerror(errno);
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    result.start_error = std::strerror(errno);
    close(report[0]);
    close(report[1]);
    return result;
  }
  if (pid == 0) child(argv, directory, stdout_path, stderr_path, report[1]);
  setpgid(pid, pid);  // also here, so the group exists before we might kill it
  close(report[1]);
  int child_errno = 0;
  ssize_t got;
  do got = read(report[0], &child_errno, sizeof child_errno);
  while (got < 0 && errno == EINTR);
  close(report[0]);
  result.started = got == 0;  // EOF: exec succeeded and closed the pipe
  if (!result.started) result.start_error = std::strerror(child_errno);

  const auto deadline = start + std::chrono::duration<double>(timeout_seconds);
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(-pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      result.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!result.timed_out) {
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  }
  return result;
}

}  // namespace shadeproof::povray::detail
