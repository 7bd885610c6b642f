#pragma once
// Work that a third-party library does on an untrusted file (assimp on a mesh, rosbag on a bag)
// runs in a child process that this one watches, so that nothing the library does with a
// malformed file harms the command: it is killed past a memory budget or a time, and a crash
// ends the child, not hsm. What the work returns comes back through a pipe.
#include <functional>
#include <string>

namespace hsm {

struct WatchedChildLimits {
  double memory_mb = 0;  // resident memory of the child (checked every 10 ms); 0: no watch
  double seconds = 0;    // wall time; also its CPU time (RLIMIT_CPU) plus 5 s; 0: none
};

struct WatchedChildResult {
  std::string output;     // what `work` returned, whole when `ok()`
  std::string exception;  // the message of an exception `work` threw (`threw`)
  bool threw = false;
  bool out_of_memory = false;  // work threw std::bad_alloc
  bool over_memory = false;    // killed past limits.memory_mb
  bool over_time = false;      // killed past limits.seconds (wall time or CPU time)
  int signal = 0;              // the signal that ended the child otherwise (a crash)
  int exit_code = 0;           // its exit code when it ended without finishing (a sanitizer)
  bool ok() const {
    return !threw && !out_of_memory && !over_memory && !over_time && signal == 0 && exit_code == 0;
  }
  // "signal 11, Segmentation fault" or "exit code 1": how the child ended when it crashed.
  std::string Crash() const;
};

// Runs `work` in a forked child: it dies with this process (PR_SET_PDEATHSIG), has its CPU time
// and (but under AddressSanitizer, whose shadow memory needs the room) its address space bound
// behind the watch, and leaves with _exit, running no destructor. Load what `work` needs (a
// plugin) before calling, so that the child loads nothing. IoError naming `what` when no child
// can be started.
WatchedChildResult RunInWatchedChild(const std::function<std::string()>& work,
                                     const WatchedChildLimits& limits, const std::string& what);

}  // namespace hsm
