#include "hsm/pipeline/plan.h"

#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/time.h"
#include "hsm/mapping/map_file.h"
#include "hsm/planning/behaviour_table.h"
#include "hsm/planning/planner.h"
#include "hsm/sim/simulator.h"
#include "hsm/sim/world.h"

namespace hsm::pipeline {
namespace {

double ParseDayTime(const std::string& s) {
  std::smatch m;
  static const std::regex kDay(R"(^\s*day\s+(\d{1,6})\s+(\d{1,2}):(\d{2})\s*$)");
  HSM_CHECK(std::regex_match(s, m, kDay), UsageError, "--time '", s, "': expected 'day D HH:MM'");
  const int h = std::stoi(m[2].str()), mi = std::stoi(m[3].str());
  HSM_CHECK(h < 24 && mi < 60, UsageError, "--time '", s, "': not a time of day");
  return std::stoll(m[1].str()) * kSecondsPerDay + h * 3600.0 + mi * 60.0;
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

// A PSL name, or a person: the PSL of their schedule block at t (else their first block's PSL
// that weekday).
int PslOf(const sim::World& w, const std::string& who, double t, const std::string& flag) {
  for (size_t i = 0; i < w.psls.size(); ++i)
    if (w.psls[i].name == who) return static_cast<int>(i);
  for (const auto& p : w.people) {
    if (p.name != who) continue;
    const auto& blocks = p.week[static_cast<int>(std::floor(t / kSecondsPerDay)) % 7];
    const double sod = std::fmod(t, kSecondsPerDay);
    for (const auto& b : blocks)
      if (sod >= b.from_s && sod < b.to_s) return b.psl;
    HSM_CHECK(!blocks.empty(), UsageError, flag, ": ", who, " has no schedule that day");
    return blocks.front().psl;
  }
  throw UsageError(flag + ": '" + who + "' is neither a PSL nor a person of the world");
}

}  // namespace

void RunPlan(const PlanOptions& f) {
  SetQuiet(f.run.quiet);
  const sim::World world = sim::LoadWorld(f.world);
  mapping::LoadedMaps maps = mapping::ReadMapFile(f.maps);
  HSM_CHECK(maps.options.labels == world.labels, DataError, f.maps,
            ": the map's labels differ from the world's");
  Config cfg = LoadConfig(f.run);
  const planning::BehaviourTable table0 = planning::ReadBehaviourTable(cfg.Child("behaviours"));
  const planning::PlannerOptions popt = planning::ReadPlannerOptions(cfg.Child("planner"));
  cfg.Finish();
  const double now = ParseDayTime(f.time);
  const std::vector<std::string> xy = Split(f.robot, ',');
  HSM_CHECK(xy.size() == 2 || xy.size() == 3, UsageError, "--robot '", f.robot,
            "': expected x,y or x,y,theta (metres, radians)");
  Eigen::Vector2d robot;
  try {
    robot = {std::stod(xy[0]), std::stod(xy[1])};
  } catch (const std::exception&) {
    throw UsageError("--robot '" + f.robot + "': not numbers");
  }
  const sim::PlanningGraph g = sim::BuildPlanningGraph(world, table0, {{"robot", robot}});
  const planning::BehaviourTable& table = g.table;
  planning::PlanningProblem p;
  p.now_s = now;
  p.nodes = g.nodes;
  p.travel_s = g.travel_s;
  p.robot_node = static_cast<int>(g.nodes.size()) - 1;
  p.carried = f.carrying;
  p.step_s = maps.options.fusion.step_s;
  p.forecasts.assign(p.nodes.size(), {});
  const int steps = static_cast<int>(std::ceil(f.forecast_window_s / p.step_s));
  for (int i = 0; i < g.num_psls; ++i) {
    auto cell = maps.places.Find(world.psls[i].name);
    if (!cell) continue;  // the map never saw this PSL
    planning::Forecast fc;
    // Presence is not part of a map file: every PSL counts as occupied (P(b_i | b_i-1) = 1).
    if (sim::MapperForecast(*maps.mapper, *cell, now, steps, &fc))
      p.forecasts[g.first_psl + i] = fc;
  }
  std::vector<planning::Candidate> requested;
  for (size_t i = 0; i < f.calls.size(); ++i) {
    const std::vector<std::string> parts = Split(f.calls[i], ':');
    HSM_CHECK(parts.size() == 2 || parts.size() == 3, UsageError, "--call '", f.calls[i],
              "': expected caller:task[:to]");
    table.Task(parts[1]);
    planning::Candidate c;
    c.task = parts[1];
    c.pickup = g.first_psl + PslOf(world, parts[0], now, "--call");
    c.target = parts.size() == 3 && !parts[2].empty()
                   ? g.first_psl + PslOf(world, parts[2], now, "--call")
                   : c.pickup;
    c.requested = true;
    c.id = std::string("call ").append(std::to_string(i));
    if (p.forecasts[c.target].contexts.empty())
      p.forecasts[c.target].contexts.assign(
          steps + 1, Distribution(world.labels.size(), 1.0 / world.labels.size()));
    requested.push_back(c);
  }
  HSM_CHECK(std::isfinite(f.min_utility) && f.min_utility >= 0, UsageError,
            "--min-utility must be >= 0, got ", f.min_utility);
  p.candidates = sim::ActiveCandidates(p, table, g, requested, f.max_candidates, {}, f.min_utility);
  HSM_CHECK(f.method == "bnb" || f.method == "dfs", UsageError, "--method must be bnb or dfs");
  const planning::Plan plan = f.method == "dfs"
                                  ? planning::PlanDepthLimitedDfs(p, table, popt, f.horizon)
                                  : planning::PlanBranchAndBound(p, table, popt, f.horizon);
  std::printf("plan at %s from (%.2f, %.2f), %zu candidates, horizon %d: score %.3f%s\n",
              FormatDayTime(now).c_str(), robot.x(), robot.y(), p.candidates.size(), f.horizon,
              plan.score, plan.optimal ? "" : " (node limit reached: not proven optimal)");
  for (const auto& s : plan.steps) {
    const std::string what = s.candidate < 0
                                 ? std::string("wait")
                                 : p.candidates[s.candidate].task + " -> " +
                                       p.nodes[p.candidates[s.candidate].target] +
                                       (p.candidates[s.candidate].requested ? " (requested)" : "");
    std::printf("  %s-%s  %-36s EU %6.2f  P(present) %.2f  term %6.2f  volume %s%s\n",
                FormatDayTime(s.start_s).c_str(), FormatDayTime(s.finish_s).c_str(), what.c_str(),
                s.expected_utility, s.success_probability, s.score_term,
                planning::VolumeName(s.volume), s.may_interrupt ? "" : "  (no interrupt)");
  }
  MakeDirs(f.run.out);
  WriteJsonFile(JoinPath(f.run.out, "plan.json"), planning::PlanToJson(plan, p));
  WriteProvenance(f.run.out, {{"world", f.world},
                              {"maps", f.maps},
                              {"time", f.time},
                              {"robot", f.robot},
                              {"horizon", f.horizon},
                              {"method", f.method},
                              {"behaviours", table0.ToJson()}});
}

}  // namespace hsm::pipeline
