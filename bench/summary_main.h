#pragma once
// The main() of hsm's Google Benchmark programs that print a summary (each figure next to its
// baseline from the same run) after the library's console table: Reporter is a
// benchmark::ConsoleReporter subclass with PrintSummary(). Another --benchmark_format gets the
// library's own reporter and no summary.
#include <benchmark/benchmark.h>

#include <string>

namespace hsm::bench {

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
