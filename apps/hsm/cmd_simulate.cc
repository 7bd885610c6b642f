// hsm simulate: runs the office service robot over simulated days with several policies (thesis
// §4.2-4.3) and writes the rewards, the task log, the hsm policy's observation log, ground truth,
// maps and snapshots.
#include <chrono>
#include <cstdio>

#include "common.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/eval/sim_render.h"
#include "hsm/mapping/mapping_options.h"
#include "hsm/planning/behaviour_table.h"
#include "hsm/planning/planner.h"
#include "hsm/sim/simulator.h"
#include "hsm/sim/world.h"

namespace hsm::app {
namespace {

struct SimulateFlags {
  CommonFlags common;
  std::string world;
  int days = -1;
  std::string policy = "all";
  int horizon = -1;
  double entropy_threshold = -1;
  bool no_snapshots = false;
};

void RunSimulate(const SimulateFlags& f) {
  SetQuiet(f.common.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  const sim::World world = sim::LoadWorld(f.world);
  Config cfg = LoadConfig(f.common);
  const std::string base = f.common.config.empty() ? "." : DirName(f.common.config);
  sim::SimulationConfig sc;
  sc.mapping = mapping::ReadMappingOptions(cfg.Child("mapping"), base, &world.labels);
  sc.behaviours = planning::ReadBehaviourTable(cfg.Child("behaviours"));
  sc.planner = planning::ReadPlannerOptions(cfg.Child("planner"));
  sim::SimulateOptions o;
  sim::ReadSimulateOptions(cfg.Child("simulate"), &o);
  cfg.Finish();
  if (f.days >= 0) o.days = f.days;
  if (f.horizon >= 0) o.horizon = f.horizon;
  if (f.entropy_threshold >= 0) o.entropy_threshold = f.entropy_threshold;
  o.seed = f.common.seed;
  o.threads = f.common.threads;
  o.policies = sim::ParsePolicies(f.policy);
  o.progress = !f.common.quiet;
  o.Check();

  const std::string out = f.common.out;
  MakeDirs(JoinPath(out, "snapshots"));
  sim::SnapshotFn snap;
  if (!f.no_snapshots)
    snap = [&](const sim::SnapshotView& v) {
      const double sod = v.t - v.day * kSecondsPerDay;
      char name[64];
      std::snprintf(name, sizeof name, "day%03d-%02d%02d.png", v.day,
                    static_cast<int>(sod / 3600) % 100, static_cast<int>(sod / 60) % 60);
      eval::RenderSimSnapshot(v, JoinPath(JoinPath(out, "snapshots"), name));
    };
  const sim::SimulationResult r = sim::Simulate(world, sc, o, snap);
  sim::WriteSimulationOutputs(r, o, world, out);
  WriteProvenance(out, {{"world", f.world},
                        {"simulate", o.ToJson()},
                        {"mapping", sc.mapping.ToJson()},
                        {"behaviours", sc.behaviours.ToJson()},
                        {"threads", o.threads}});
  const double secs = SecondsSince(t0);
  const sim::PolicyResult* oracle = r.Find(sim::Policy::kOracle);
  double oracle_total = 0;
  if (oracle)
    for (const auto& d : oracle->days) oracle_total += d.reward;
  for (const auto& p : r.policies) {
    double total = 0;
    int tasks = 0, dist = 0;
    for (const auto& d : p.days) {
      total += d.reward;
      tasks += d.tasks;
      dist += d.disturbances;
    }
    char line[256];
    std::snprintf(line, sizeof line,
                  "%-10s reward %9.1f  ratio to oracle %s  tasks %d  disturbances %d",
                  sim::PolicyName(p.policy), total,
                  oracle && oracle_total > 0 ? std::to_string(total / oracle_total).c_str() : "-",
                  tasks, dist);
    LogInfo(line);
  }
  char done[128];
  std::snprintf(done, sizeof done, "simulated %d days in %.2f s; outputs in ", o.days, secs);
  LogInfo(std::string(done).append(out));
}

}  // namespace

void RegisterSimulate(CLI::App& app) {
  static SimulateFlags flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      &app, "simulate",
      "Simulate the office service robot over days and compare policies (thesis §4.2-4.3).\n\n"
      "Policies (--policy all runs them on the same sampled days, in parallel with --threads):\n"
      "  hsm         mapping; passive service while the Instant map's mean entropy is above\n"
      "              simulate.entropy_threshold, else active service with the task planner\n"
      "  passive     mapping and passive service only (patrol, calls served in order)\n"
      "  no-history  active service with mapping options without periodicities\n"
      "  oracle      active service with the true contexts and presence as forecasts\n"
      "In active service the robot looks at the person on arriving at a target, then serves,\n"
      "waits for the context the map predicts, drops the task or (a call that would disturb)\n"
      "defers it. A call is context evidence for the caller's place.\n"
      "--config YAML may hold mapping:, behaviours:, planner: and simulate: sections\n"
      "(simulate: days, horizon, forecast_window_s, max_candidates, entropy_threshold,\n"
      "mode_entropy (forecast | instant | local), presence_slot_s, presence_prior_present,\n"
      "presence_prior_absent, presence_pooling_ticks, presence_memory_s, presence_history,\n"
      "call_evidence_floor, repeat_cooldown_s, dwell_s, min_utility, arrival_check,\n"
      "arrival_looks, arrival_wait_s, arrival_defer_s, arrival_switch_margin,\n"
      "snapshot_times: [\"13:30\", ...]; every key in lib/hsm/sim/simulator.h).\n"
      "Outputs in --out: days.csv, summary.json (hsm.simulation), summary.md, tasks.jsonl\n"
      "(finished tasks, and those dropped or deferred at the target with their outcome),\n"
      "observations.jsonl + truth.jsonl (a replay dataset of the hsm policy), maps.json,\n"
      "snapshots/dayNNN-HHMM.png, effective-config.json, VERSION.\n\n"
      "Examples:\n"
      "  hsm simulate --world configs/worlds/thesis-4.3/world.yaml --days 3 \\\n"
      "      --config configs/worlds/thesis-4.3/simulate.yaml --out out/sim\n"
      "  hsm simulate --world configs/worlds/willow/world.yaml --days 30 --threads 2 \\\n"
      "      --config configs/simulate-large-office.yaml --out out/w");
  AddCommonFlags(c, &f->common, "out/simulate");
  c->add_option("--world", f->world, "world file (YAML, lib/hsm/sim/world.h)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--days", f->days, "simulated days (default: simulate.days, 7)");
  c->add_option(
       "--policy", f->policy,
       "all, or a comma-separated list of hsm, passive, no-history, oracle (e.g. hsm,oracle)")
      ->capture_default_str();
  c->add_option("--horizon", f->horizon, "planner horizon N_p, tasks (default 4)");
  c->add_option("--entropy-threshold", f->entropy_threshold,
                "mode switch threshold, nats (default simulate.entropy_threshold, 1.2)");
  c->add_flag("--no-snapshots", f->no_snapshots, "do not write PNG snapshots");
  c->callback([f] { RunSimulate(*f); });
}

}  // namespace hsm::app
