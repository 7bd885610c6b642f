#pragma once
// The main() of hsm's Google Benchmark programs that print a summary (each figure next to its
// baseline from the same run) after the library's console table: Reporter is a
// benchmark::ConsoleReporter subclass with PrintSummary(). Another --benchmark_format gets the
// library's own reporter and no summary.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hsm::bench {

// The console reporter (colour on a terminal, as the library's default) that also hands every
// kept run to Keep(): the one iteration run, or with repetitions their mean; failed runs are not
// kept. Subclasses gather what their PrintSummary() needs.
class KeepingReporter : public benchmark::ConsoleReporter {
 public:
  KeepingReporter() : ConsoleReporter(::isatty(STDOUT_FILENO) ? OO_Color : OO_None) {}

  void ReportRuns(const std::vector<Run>& reports) override {
    for (const Run& r : reports) {
      if (r.error_occurred) continue;
      const bool mean = r.run_type == Run::RT_Aggregate && r.aggregate_name == "mean";
      if (r.run_type != Run::RT_Iteration && !mean) continue;
      Keep(r);
    }
    ConsoleReporter::ReportRuns(reports);
  }

 protected:
  virtual void Keep(const Run& r) = 0;
};

// A KeepingReporter that keeps each run's "frames_per_s" counter; FramesPerS(name) finds a run by
// its name or by its name before a "/..." suffix (arguments, "/min_time:...").
class FrameRateReporter : public KeepingReporter {
 protected:
  void Keep(const Run& r) override {
    if (auto it = r.counters.find("frames_per_s"); it != r.counters.end())
      frames_per_s_[r.benchmark_name()] = it->second.value;
  }
  std::optional<double> FramesPerS(const std::string& name) const {
    for (const auto& [n, v] : frames_per_s_)
      if (n == name || n.starts_with(name + "/")) return v;
    return std::nullopt;
  }

 private:
  std::map<std::string, double> frames_per_s_;
};

template <typename Reporter>
int RunWithSummary(int argc, char** argv) {
  bool console = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.starts_with("--benchmark_format") && a != "--benchmark_format=console") console = false;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!console) {
    benchmark::RunSpecifiedBenchmarks();
  } else {
    Reporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.PrintSummary();
  }
  benchmark::Shutdown();
  return 0;
}

}  // namespace hsm::bench
