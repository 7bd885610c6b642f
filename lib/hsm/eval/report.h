#pragma once
// Reports: JSON (machine-readable, format hsm.<kind>) and Markdown (for people) side by side.
#include <string>
#include <vector>

#include "hsm/eval/timeline_benchmark.h"

namespace hsm::eval {

// A Markdown table from a header row and data rows.
std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows);
std::string Fixed(double v, int decimals);

struct TimelineReportInfo {
  std::string dataset;
  int days = 0;
  std::vector<std::string> labels;
  std::string learn_from, classifier_mode;
  uint64_t seed = 1;
};

// Writes <dir>/timeline-report.json (format hsm.timeline-report), timeline-report.md (both
// deterministic) and timing.json (wall time of every run).
void WriteTimelineReport(const std::string& dir, const TimelineReportInfo& info,
                         const std::vector<TimelineResult>& results);

}  // namespace hsm::eval
