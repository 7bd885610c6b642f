#pragma once
// Error types of the hsm library. The library throws these and never exits; apps/hsm maps
// them to process exit codes (0 ok, 1 data/runtime, 2 usage/config).
#include <sstream>
#include <stdexcept>
#include <string>

namespace hsm {

// kExitRegressed: a comparison of figures found one that regressed (hsm eval compare), as the
// nightly evaluation script exits too.
enum ExitCode : int { kExitOk = 0, kExitData = 1, kExitUsage = 2, kExitRegressed = 3 };

class Error : public std::runtime_error {
 public:
  Error(const std::string& what, int exit_code) : std::runtime_error(what), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

// Input data that breaks its format or contract (a bad record, a malformed file).
class DataError : public Error {
 public:
  explicit DataError(const std::string& what) : Error(what, kExitData) {}
};

// A file that cannot be opened, read or written.
class IoError : public Error {
 public:
  explicit IoError(const std::string& what) : Error(what, kExitData) {}
};

// A bad configuration: unknown key, value out of range, inconsistent options.
class ConfigError : public Error {
 public:
  explicit ConfigError(const std::string& what) : Error(what, kExitUsage) {}
};

// A bad command line.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& what) : Error(what, kExitUsage) {}
};

// "file:line: " prefix for messages; line <= 0 gives "file: ".
std::string Where(const std::string& file, long line = 0);

namespace internal {
template <typename... Args>
std::string Concat(const Args&... args) {
  std::ostringstream os;
  os.precision(15);  // timestamps like 1.7e9 s print in full
  (os << ... << args);
  return os.str();
}
}  // namespace internal

}  // namespace hsm

// HSM_CHECK(cond, ErrorType, message parts...): throws ErrorType(concat(parts)) if !cond.
#define HSM_CHECK(cond, ErrorType, ...)                                 \
  do {                                                                  \
    if (!(cond)) throw ErrorType(::hsm::internal::Concat(__VA_ARGS__)); \
  } while (false)
