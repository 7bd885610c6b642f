// hsm plan: one service decision (thesis §3.4.2) from saved context maps: the robot's state, the
// world's planning graph and the maps' forecasts give a planning problem; prints the plan and
// writes plan.json (hsm.plan).
#include "common.h"
#include "hsm/pipeline/plan.h"

namespace hsm::app {

void RegisterPlan(CLI::App& app) {
  static pipeline::PlanOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      &app, "plan",
      "One service decision from saved context maps (thesis §3.4.2, eq. 2.21-2.22).\n\n"
      "Candidates: for every PSL of the world the tasks with a positive utility in some\n"
      "context (the best --max-candidates by forecast expected utility) plus the --call\n"
      "requests. Forecasts: the maps' N-step predictions; presence is not stored in map files,\n"
      "so every PSL counts as occupied. --config may hold behaviours: and planner: sections.\n"
      "Prints the plan with expected utilities and writes --out/plan.json (hsm.plan).\n\n"
      "Examples:\n"
      "  hsm plan --world configs/worlds/thesis-4.3/world.yaml --maps out/sim/maps.json \\\n"
      "      --time 'day 3 13:05' --robot 10,6 --call manager:deliver_document:boss --out out/p");
  AddCommonFlags(c, &f->run, "out/plan", kConfigFlag);
  c->add_option("--world", f->world, "world file (YAML)")->required()->check(CLI::ExistingFile);
  c->add_option("--maps", f->maps, "map file (hsm.maps: maps.json or maps.hsmb)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--time", f->time, "decision time, 'day D HH:MM'")->required();
  c->add_option("--robot", f->robot, "robot position x,y[,theta] (metres)")->required();
  c->add_option("--carrying", f->carrying, "item tokens carried (e.g. coffee)");
  c->add_option("--call", f->calls, "pending call caller:task[:to] (PSL or person names)");
  c->add_option("--horizon", f->horizon, "tasks per plan, N_p")->capture_default_str();
  c->add_option("--method", f->method, "bnb (branch and bound) or dfs (thesis' search)")
      ->capture_default_str();
  c->add_option("--max-candidates", f->max_candidates, "unrequested candidates kept")
      ->capture_default_str();
  c->add_option("--min-utility", f->min_utility,
                "unrequested candidates need a best presence * EU over the window of at least "
                "this (simulate.min_utility)")
      ->capture_default_str();
  c->add_option("--forecast-window", f->forecast_window_s, "seconds of forecast")
      ->capture_default_str();
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunPlan(*f); });
}

}  // namespace hsm::app
