#include "hsm/core/progress.h"

#include <unistd.h>

#include <cstdio>

#include "hsm/core/log.h"

namespace hsm {

Progress::Progress(std::string label, long long total)
    : label_(std::move(label)),
      total_(total),
      enabled_(!IsQuiet() && ::isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() { Finish(); }

void Progress::Update(long long done) {
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(200) && done < total_) return;
  last_ = now;
  const double s = std::chrono::duration<double>(now - start_).count();
  if (total_ > 0)
    std::fprintf(stderr, "\r%s: %lld/%lld (%.1f%%) %.1fs", label_.c_str(), done, total_,
                 100.0 * static_cast<double>(done) / total_, s);
  else  // total unknown (a streamed log): the count so far
    std::fprintf(stderr, "\r%s: %lld %.1fs", label_.c_str(), done, s);
  std::fflush(stderr);
}

void Progress::Finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\r%s: done in %.1fs\033[K\n", label_.c_str(), s);
}

}  // namespace hsm
