#include "hsm/core/watched_child.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <new>

#include "hsm/core/error.h"
#include "hsm/core/limits.h"

namespace hsm {

namespace {

// Whether this build runs under AddressSanitizer, whose shadow memory an address-space limit
// would leave no room for.
constexpr bool kAddressSanitizer =
#if defined(__SANITIZE_ADDRESS__)
    true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    true;
#else
    false;
#endif
#else
    false;
#endif

// The child's first byte says how `work` ended.
constexpr char kReturned = '\0', kThrew = '\1', kOutOfMemory = '\2';

[[noreturn]] void ChildMain(const std::function<std::string()>& work,
                            const WatchedChildLimits& limits, int fd, pid_t parent) {
  // Never outlives the command (it shares its output folder's lock), nor loops unwatched.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(4);
  if (limits.seconds > 0) {
    const rlim_t cpu = static_cast<rlim_t>(limits.seconds) + 5;
    const rlimit c{cpu, cpu};
    ::setrlimit(RLIMIT_CPU, &c);
  }
  if (limits.memory_mb > 0 && !kAddressSanitizer) {
    // A hard bound behind the watch: what is mapped now and the budget.
    const rlim_t bytes = static_cast<rlim_t>((AddressSpaceMb() + limits.memory_mb) * 1e6);
    const rlimit r{bytes, bytes};
    ::setrlimit(RLIMIT_AS, &r);
  }
  std::string out;
  try {
    out = std::string(1, kReturned) + work();
  } catch (const std::bad_alloc&) {
    out = std::string(1, kOutOfMemory);
  } catch (const std::exception& e) {
    out = std::string(1, kThrew) + e.what();
  } catch (...) {
    out = std::string(1, kThrew) + "unknown error";
  }
  for (size_t done = 0; done < out.size();) {
    const ssize_t n = ::write(fd, out.data() + done, out.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(3);
    done += static_cast<size_t>(n);
  }
  ::_exit(0);
}

}  // namespace

std::string WatchedChildResult::Crash() const {
  if (signal != 0) return internal::Concat("signal ", signal, ", ", strsignal(signal));
  return internal::Concat("exit code ", exit_code);
}

WatchedChildResult RunInWatchedChild(const std::function<std::string()>& work,
                                     const WatchedChildLimits& limits, const std::string& what) {
  int fds[2];
  HSM_CHECK(::pipe2(fds, O_CLOEXEC) == 0, IoError, what,
            ": cannot start a child process: ", std::strerror(errno));
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string err = std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    throw IoError(what + ": cannot start a child process: " + err);
  }
  if (pid == 0) {
    ::close(fds[0]);
    ChildMain(work, limits, fds[1], parent);
  }
  ::close(fds[1]);
  WatchedChildResult r;
  std::string got;
  const auto start = std::chrono::steady_clock::now();
  char buf[1 << 16];
  for (;;) {
    pollfd pfd{fds[0], POLLIN, 0};
    const int ready = ::poll(&pfd, 1, 10);
    if (ready > 0) {
      const ssize_t n = ::read(fds[0], buf, sizeof buf);
      if (n > 0) {
        got.append(buf, static_cast<size_t>(n));
        continue;
      }
      if (n == 0) break;  // the child closed the pipe: done, or dead
      if (errno != EINTR && errno != EAGAIN) break;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.over_memory = limits.memory_mb > 0 && ResidentMemoryMb(pid) > limits.memory_mb;
    r.over_time = limits.seconds > 0 && seconds > limits.seconds;
    if (r.over_memory || r.over_time) {
      ::kill(pid, SIGKILL);
      break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (r.over_memory || r.over_time) return r;
  if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
    r.over_time = r.signal == SIGXCPU;  // past its CPU time
    if (r.over_time) r.signal = 0;
    return r;
  }
  // Under a sanitizer a crash is reported and ends in an exit code.
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || got.empty()) {
    r.exit_code = WIFEXITED(status) && WEXITSTATUS(status) != 0 ? WEXITSTATUS(status) : -1;
    return r;
  }
  r.out_of_memory = got[0] == kOutOfMemory;
  r.threw = got[0] == kThrew;
  (r.threw ? r.exception : r.output) = got.substr(1);
  return r;
}

}  // namespace hsm
