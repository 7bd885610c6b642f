#pragma once
// hsm eval anomalies: routine anomalies planted into an activity timeline, scored by the
// surprisal of what the maps observe (eval/anomaly_eval.h).
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct EvalAnomaliesOptions {
  RunOptions run;       // the common flags the command takes
  std::string dir;      // <dir>: timeline folder (activity.min, location.min, *.names)
  std::string mapping;  // --mapping: label mapping YAML of the activities (optional)
  int test_days = 28;   // --test-days: the last days, where anomalies are planted and scored
  double window_h = 2;  // --window-h: hours a window unit spans
  double false_alarm_rate = 0.05;  // --false-alarm-rate: of normal units the threshold flags
  std::vector<std::string> kinds = {"context", "absent", "swap"};  // --kinds
};

// Runs `hsm eval anomalies` (docs/commands/timeline.md): writes anomalies.json, anomalies.csv,
// anomalies.md and roc.png into o.run.out; hsm::Error subclasses on bad input.
void RunEvalAnomalies(const EvalAnomaliesOptions& o);

}  // namespace hsm::pipeline
