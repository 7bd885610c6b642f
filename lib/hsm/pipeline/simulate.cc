#include "hsm/pipeline/simulate.h"

#include <chrono>
#include <cstdio>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/mapping/mapping_options.h"
#include "hsm/planning/behaviour_table.h"
#include "hsm/planning/planner.h"
#include "hsm/sim/simulator.h"
#include "hsm/sim/world.h"
#include "hsm/viz/sim_snapshot.h"

namespace hsm::pipeline {

void RunSimulate(const SimulateCommandOptions& f) {
  SetQuiet(f.run.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  const sim::World world = sim::LoadWorld(f.world);
  Config cfg = LoadConfig(f.run);
  const std::string base = ConfigDir(f.run);
  sim::SimulationConfig sc;
  sc.mapping = mapping::ReadMappingOptions(cfg.Child("mapping"), base, &world.labels, &sc.mapping);
  sc.behaviours = planning::ReadBehaviourTable(cfg.Child("behaviours"));
  sc.planner = planning::ReadPlannerOptions(cfg.Child("planner"));
  sim::SimulateOptions o;
  sim::ReadSimulateOptions(cfg.Child("simulate"), &o);
  cfg.Finish();
  if (f.days >= 0) o.days = f.days;
  if (f.horizon >= 0) o.horizon = f.horizon;
  if (f.entropy_threshold >= 0) o.entropy_threshold = f.entropy_threshold;
  o.seed = f.run.seed;
  o.threads = f.run.threads;
  o.policies = sim::ParsePolicies(f.policy);
  o.progress = !f.run.quiet;
  o.binary_maps = MapFileExtension(f.map_format) == ".hsmb";
  o.Check();

  const std::string out = f.run.out;
  MakeDirs(JoinPath(out, "snapshots"));
  sim::SnapshotFn snap;
  if (!f.no_snapshots)
    snap = [&](const sim::SnapshotView& v) {
      const double sod = v.t - v.day * kSecondsPerDay;
      char name[64];
      std::snprintf(name, sizeof name, "day%03d-%02d%02d.png", v.day,
                    static_cast<int>(sod / 3600) % 100, static_cast<int>(sod / 60) % 60);
      viz::RenderSimSnapshot(v, JoinPath(JoinPath(out, "snapshots"), name));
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

}  // namespace hsm::pipeline
