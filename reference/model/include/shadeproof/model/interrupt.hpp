// What an interrupted command leaves behind: nothing. The temporary files and directories
// being written and the process groups of running child programs are registered here; on
// SIGINT, SIGTERM or SIGHUP the process kills those groups, removes those paths and exits
// with 128 + the signal number (docs/robustness.md, "Processes").
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <string>

namespace shadeproof::model {

// Called once, first thing in main(), before any thread starts: blocks the three signals in
// every thread and leaves their handling to one thread that waits for them; a signal the
// process was started ignoring stays ignored. Without it (a library user, a unit test)
// signals keep their action and nothing is cleaned up.
void handle_interrupts();
// The signals handle_interrupts took over (empty before): a child program gets them back.
const sigset_t& interrupt_signal_set();

// A path removed (recursively) if the process is interrupted while the object lives. The
// destructor only unregisters: removing it otherwise is the owner's business.
class TemporaryPath {
 public:
  explicit TemporaryPath(std::string path);
  ~TemporaryPath();
  TemporaryPath(const TemporaryPath&) = delete;
  TemporaryPath& operator=(const TemporaryPath&) = delete;

 private:
  std::string path_;
};

// Runs `start` (which creates a child in its own process group and returns its id, or -1)
// with the registry locked, so that an interrupt either comes before the child exists or
// finds it registered. The group is killed on interrupt until forget_child_group(id).
pid_t start_child_group(pid_t (*start)(void*), void* context);
void forget_child_group(pid_t group);

// In a child forked without exec (process.hpp, run_forked), first thing: the registry copied
// from the parent (locked by start_child_group during the fork, and listing the parent's
// paths and groups) is set aside for an empty one, so that what the child registers — an
// output it writes — neither deadlocks nor removes the parent's files.
void reset_interrupts_in_forked_child();

}  // namespace shadeproof::model
