// hsm simulate: runs the office service robot over simulated days with several policies (thesis
// §4.2-4.3) and writes the rewards, the task log, the hsm policy's observation log, ground truth,
// maps and snapshots.
#include "common.h"
#include "hsm/pipeline/simulate.h"

namespace hsm::app {

void RegisterSimulate(CLI::App& app) {
  static pipeline::SimulateCommandOptions flags;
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
  AddCommonFlags(c, &f->run, "out/simulate");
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
  AddMapFormatFlag(c, &f->map_format);
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunSimulate(*f); });
}

}  // namespace hsm::app
