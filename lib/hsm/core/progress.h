#pragma once
// Progress of long work on a terminal: a single updating line on stderr, at most a few times a
// second. Silent when stderr is not a TTY (cron) or when --quiet was given.
#include <chrono>
#include <string>

namespace hsm {

class Progress {
 public:
  // total <= 0: unknown, the line shows the count so far.
  Progress(std::string label, long long total);
  ~Progress();
  // Reports that `done` of `total` units are finished.
  void Update(long long done);
  void Finish();
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  long long total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace hsm
