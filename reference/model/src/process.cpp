// run_process, run_forked: fork (and exec without a shell), poll with a deadline, kill the
// process group.
#include "shadeproof/model/process.hpp"

#include "shadeproof/model/interrupt.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <thread>

namespace shadeproof::model {
namespace {

struct Launch {
  std::vector<char*> argv;
  const ProcessOptions* options;
  int report_fd;  // the write end of the close-on-exec pipe
  const sigset_t* handled;  // the signals to give back to the program
  const std::function<int()>* work = nullptr;  // run_forked: run this instead of exec
};

// In the child, between fork and exec: only async-signal-safe calls. A failure is reported
// through the close-on-exec pipe as errno, then _exit.
[[noreturn]] void child(const Launch& launch) {
  setpgid(0, 0);
  // The parent blocks the interrupt signals it handles (interrupt.hpp); the program gets
  // them back with their default action (its mask otherwise as ours, usually empty).
  const sigset_t& handled = *launch.handled;
  sigprocmask(SIG_UNBLOCK, &handled, nullptr);
  for (int s : {SIGINT, SIGTERM, SIGHUP})
    if (sigismember(&handled, s) == 1) signal(s, SIG_DFL);
  const ProcessOptions& o = *launch.options;
  int error = 0;
  const int in = open("/dev/null", O_RDONLY);
  const int out = open(o.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const int err = open(o.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (in < 0 || out < 0 || err < 0 || dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0 ||
      (!o.directory.empty() && chdir(o.directory.c_str()) != 0)) {
    error = errno;
  } else if (launch.work != nullptr) {
    // run_forked: no exec. Closing the pipe tells the parent the child started; the work's
    // exceptions end it with 70 (an internal error).
    reset_interrupts_in_forked_child();
    close(launch.report_fd);
    int code = 70;
    try {
      code = (*launch.work)();
    } catch (...) {
      code = 70;
    }
    std::fflush(nullptr);
    _exit(code);
  } else {
    execvp(launch.argv[0], launch.argv.data());
    error = errno;
  }
  (void)!write(launch.report_fd, &error, sizeof error);
  _exit(127);
}

pid_t fork_child(void* context) {
  const Launch& launch = *static_cast<const Launch*>(context);
  const pid_t pid = fork();
  if (pid == 0) child(launch);
  if (pid > 0) setpgid(pid, pid);  // also here, so the group exists before it is killed
  return pid;
}

// Starts the child of `launch`, waits for it at most the time limit, reaps it.
ProcessResult run_launch(Launch& launch, const ProcessOptions& options) {
  ProcessResult result;
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) {
    result.start_error = std::strerror(errno);
    return result;
  }
  launch.report_fd = report[1];
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = start_child_group(fork_child, &launch);
  if (pid < 0) {
    result.start_error = std::strerror(errno);
    close(report[0]);
    close(report[1]);
    return result;
  }
  close(report[1]);
  int child_errno = 0;
  ssize_t got;
  do got = read(report[0], &child_errno, sizeof child_errno);
  while (got < 0 && errno == EINTR);
  close(report[0]);
  result.started = got == 0;  // EOF: exec succeeded and closed the pipe
  if (!result.started) result.start_error = std::strerror(child_errno);

  const auto deadline = start + std::chrono::duration<double>(options.time_limit_seconds);
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) break;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      kill(-pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      result.timed_out = true;
      break;
    }
    // Short polls at first: most renders of a small scene take milliseconds.
    std::this_thread::sleep_for(std::chrono::milliseconds(now - start < std::chrono::seconds(1) ? 2 : 20));
  }
  forget_child_group(pid);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!result.timed_out) {
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  }
  return result;
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& args, const ProcessOptions& options) {
  Launch launch{{}, &options, -1, &interrupt_signal_set()};
  for (const auto& a : args) launch.argv.push_back(const_cast<char*>(a.c_str()));
  launch.argv.push_back(nullptr);
  return run_launch(launch, options);
}

ProcessResult run_forked(const std::function<int()>& work, const ProcessOptions& options) {
  std::fflush(nullptr);  // nothing buffered is written twice
  Launch launch{{}, &options, -1, &interrupt_signal_set(), &work};
  return run_launch(launch, options);
}

}  // namespace shadeproof::model
