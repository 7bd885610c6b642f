#pragma once
// hsm plan: one service decision (thesis §3.4.2) from saved context maps: the robot's state, the
// world's planning graph and the maps' forecasts give a planning problem; prints the plan and
// writes plan.json (hsm.plan).
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"
#include "hsm/sim/simulator.h"

namespace hsm::pipeline {

struct PlanOptions {
  RunOptions run;                     // the common flags the command takes
  std::string world;                  // --world: world file (YAML)
  std::string maps;                   // --maps: maps.json (hsm.maps)
  std::string time;                   // --time: decision time, 'day D HH:MM'
  std::string robot;                  // --robot: robot position x,y[,theta] (metres)
  std::string method = "bnb";         // --method: bnb (branch and bound) or dfs (thesis' search)
  std::vector<std::string> carrying;  // --carrying: item tokens carried (e.g. coffee)
  std::vector<std::string> calls;     // --call: pending call caller:task[:to] (PSL or person names)
  int horizon = 4;                    // --horizon: tasks per plan, N_p
  int max_candidates = 24;            // --max-candidates: unrequested candidates kept
  double forecast_window_s = 3600;    // --forecast-window: seconds of forecast
  // --min-utility: unrequested candidates need a best presence * EU over the window of at
  // least this (simulate.min_utility)
  double min_utility = sim::SimulateOptions{}.min_utility;
};

// Runs `hsm plan` (docs/commands/simulate.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunPlan(const PlanOptions& o);

}  // namespace hsm::pipeline
