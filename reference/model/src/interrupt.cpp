// Interrupt handling (interrupt.hpp): one thread waits for the signals the others block, so
// the cleanup runs in an ordinary context (a mutex, std::filesystem) rather than a handler.
#include "shadeproof/model/interrupt.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <set>
#include <thread>

namespace shadeproof::model {
namespace {

struct Registry {
  std::mutex mutex;
  std::multiset<std::string> paths;
  std::set<pid_t> groups;
};

Registry*& registry_instance() {
  static Registry* instance = new Registry;  // never destroyed: the waiter may outlive main
  return instance;
}
Registry& registry() { return *registry_instance(); }

sigset_t handled_signals;  // written once by handle_interrupts, before any thread starts

// SIGINT, SIGTERM and SIGHUP, but not one this process was started ignoring (a background job
// of a script ignores SIGINT, nohup SIGHUP): that one stays ignored.
sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction current;
    if (sigaction(s, nullptr, &current) == 0 && current.sa_handler != SIG_IGN) sigaddset(&set, s);
  }
  return set;
}

[[noreturn]] void wait_and_clean_up(sigset_t set) {
  int signal_number = SIGTERM;
  while (sigwait(&set, &signal_number) != 0) {
  }
  Registry& r = registry();
  r.mutex.lock();  // held until _exit: nothing new is started or registered meanwhile
  for (pid_t group : r.groups) kill(-group, SIGKILL);
  for (const std::string& path : r.paths) {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  _exit(128 + signal_number);
}

}  // namespace

void handle_interrupts() {
  const sigset_t set = interrupt_signals();
  handled_signals = set;
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread(wait_and_clean_up, set).detach();
}

TemporaryPath::TemporaryPath(std::string path) : path_(std::move(path)) {
  const std::lock_guard lock(registry().mutex);
  registry().paths.insert(path_);
}

TemporaryPath::~TemporaryPath() {
  const std::lock_guard lock(registry().mutex);
  const auto it = registry().paths.find(path_);
  if (it != registry().paths.end()) registry().paths.erase(it);
}

pid_t start_child_group(pid_t (*start)(void*), void* context) {
  const std::lock_guard lock(registry().mutex);
  const pid_t group = start(context);
  if (group > 0) registry().groups.insert(group);
  return group;
}

const sigset_t& interrupt_signal_set() { return handled_signals; }

void reset_interrupts_in_forked_child() {
  // The parent's registry, its mutex held by start_child_group at the fork, stays the
  // parent's: the child starts an empty one of its own (the old one is left, not destroyed).
  registry_instance() = new Registry;
}

void forget_child_group(pid_t group) {
  const std::lock_guard lock(registry().mutex);
  registry().groups.erase(group);
}

}  // namespace shadeproof::model
