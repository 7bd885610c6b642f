#pragma once
// hsm simulate: runs the office service robot over simulated days with several policies (thesis
// §4.2-4.3) and writes the rewards, the task log, the hsm policy's observation log, ground truth,
// maps and snapshots.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct SimulateCommandOptions {
  RunOptions run;     // the common flags the command takes
  std::string world;  // --world: world file (YAML, lib/hsm/sim/world.h)
  int days = -1;      // --days: simulated days (default: simulate.days, 7)
  // --policy: all, or a comma-separated list of hsm, passive, no-history, oracle (e.g. hsm,oracle)
  std::string policy = "all";
  int horizon = -1;  // --horizon: planner horizon N_p, tasks (default 4)
  // --entropy-threshold: mode switch threshold, nats (default simulate.entropy_threshold, 1.2)
  double entropy_threshold = -1;
  bool no_snapshots = false;        // --no-snapshots: do not write PNG snapshots
  std::string map_format = "json";  // --map-format: json (maps.json) or binary (maps.hsmb)
};

// Runs `hsm simulate` (docs/commands/simulate.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunSimulate(const SimulateCommandOptions& o);

}  // namespace hsm::pipeline
