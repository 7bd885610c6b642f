// The outputs of `hsm simulate` (simulator.h): the summary JSON, days.csv, summary.md and the
// logged policy's logs and maps.
#include <cstdio>
#include <initializer_list>
#include <string>
#include <string_view>

#include "hsm/core/binary_json.h"
#include "hsm/core/file.h"
#include "hsm/core/json.h"
#include "hsm/io/observation_log.h"
#include "hsm/sim/simulator.h"

namespace hsm::sim {

Json SimulationSummaryJson(const SimulationResult& r, const SimulateOptions& o) {
  Json j = JsonHeader("simulation", 1);
  j["options"] = o.ToJson();
  const PolicyResult* oracle = r.Find(Policy::kOracle);
  Json pols = Json::object();
  for (const PolicyResult& p : r.policies) {
    Json days = Json::array();
    double total = 0, oracle_total = 0;
    int tasks = 0, dist = 0, obs = 0, calls = 0, served = 0, dropped = 0, deferred = 0;
    for (size_t d = 0; d < p.days.size(); ++d) {
      const DayStats& s = p.days[d];
      Json dj = {{"day", s.day},
                 {"reward", s.reward},
                 {"tasks", s.tasks},
                 {"disturbances", s.disturbances},
                 {"observations", s.observations},
                 {"active_ticks", s.active_ticks},
                 {"passive_ticks", s.passive_ticks},
                 {"calls", s.calls},
                 {"calls_served", s.calls_served},
                 {"dropped", s.dropped},
                 {"deferred", s.deferred},
                 {"mean_entropy_start_of_day", p.mean_entropy_start_of_day.at(d)},
                 {"mean_entropy_end_of_day", p.mean_entropy_end_of_day.at(d)}};
      if (oracle) {
        const double orw = oracle->days[d].reward;
        dj["ratio_to_oracle"] = orw > 0 ? Json(s.reward / orw) : Json(nullptr);
        oracle_total += orw;
      }
      total += s.reward;
      tasks += s.tasks;
      dist += s.disturbances;
      obs += s.observations;
      calls += s.calls;
      served += s.calls_served;
      dropped += s.dropped;
      deferred += s.deferred;
      days.push_back(dj);
    }
    Json pj = {{"days", days},           {"total_reward", total}, {"tasks", tasks},
               {"disturbances", dist},   {"observations", obs},   {"calls", calls},
               {"calls_served", served}, {"dropped", dropped},    {"deferred", deferred}};
    if (oracle)
      pj["ratio_to_oracle"] = oracle_total > 0 ? Json(total / oracle_total) : Json(nullptr);
    pols[PolicyName(p.policy)] = pj;
  }
  j["policies"] = pols;
  return j;
}

namespace {

std::string Fixed(double v, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Appends the pieces to *out. (GCC 12 at -O3 warns, falsely, -Wrestrict on "literal" +
// std::to_string(...) in this file's per-day table.)
void Append(std::string* out, std::initializer_list<std::string_view> pieces) {
  for (std::string_view p : pieces) out->append(p);
}

}  // namespace

void WriteSimulationOutputs(const SimulationResult& r, const SimulateOptions& o, const World& w,
                            const std::string& dir) {
  const Json summary = SimulationSummaryJson(r, o);
  WriteJsonFile(JoinPath(dir, "summary.json"), summary);
  const PolicyResult* oracle = r.Find(Policy::kOracle);
  auto ratio = [&](double v, double orw) { return orw > 0 ? Fixed(v / orw, 3) : std::string(); };
  // days.csv
  std::string csv =
      "day,policy,reward,ratio_to_oracle,tasks,disturbances,observations,active_ticks,"
      "passive_ticks,calls,calls_served,dropped,deferred\n";
  for (int d = 0; d < o.days; ++d)
    for (const PolicyResult& p : r.policies) {
      const DayStats& s = p.days[d];
      csv += std::to_string(d) + "," + PolicyName(p.policy) + "," + Fixed(s.reward, 3) + "," +
             (oracle ? ratio(s.reward, oracle->days[d].reward) : std::string()) + "," +
             std::to_string(s.tasks) + "," + std::to_string(s.disturbances) + "," +
             std::to_string(s.observations) + "," + std::to_string(s.active_ticks) + "," +
             std::to_string(s.passive_ticks) + "," + std::to_string(s.calls) + "," +
             std::to_string(s.calls_served) + "," + std::to_string(s.dropped) + "," +
             std::to_string(s.deferred) + "\n";
    }
  AtomicWriteFile(JoinPath(dir, "days.csv"), csv);
  // summary.md
  std::string md = "# hsm simulate: " + w.path + "\n\n";
  md += std::to_string(o.days) + " days, seed " + std::to_string(o.seed) + ", horizon " +
        std::to_string(o.horizon) + ", entropy threshold " + Fixed(o.entropy_threshold, 3) +
        " nats.\n\n## Totals\n\n| policy | reward | ratio to oracle | tasks | disturbances | "
        "calls served |\n|---|---|---|---|---|---|\n";
  for (const PolicyResult& p : r.policies) {
    const Json& pj = summary["policies"][PolicyName(p.policy)];
    md += std::string("| ") + PolicyName(p.policy) + " | " +
          Fixed(pj["total_reward"].get<double>()) + " | " +
          (pj.contains("ratio_to_oracle") && pj["ratio_to_oracle"].is_number()
               ? Fixed(pj["ratio_to_oracle"].get<double>(), 3)
               : std::string("-")) +
          " | " + std::to_string(pj["tasks"].get<int>()) + " | " +
          std::to_string(pj["disturbances"].get<int>()) + " | " +
          std::to_string(pj["calls_served"].get<int>()) + "/" +
          std::to_string(pj["calls"].get<int>()) + " |\n";
  }
  md += "\n## Per day (reward / ratio to oracle / tasks / disturbances)\n\n| day |";
  for (const PolicyResult& p : r.policies) md += std::string(" ") + PolicyName(p.policy) + " |";
  md += "\n|---|";
  for (size_t i = 0; i < r.policies.size(); ++i) md += "---|";
  md += "\n";
  for (int d = 0; d < o.days; ++d) {
    Append(&md, {"| ", std::to_string(d), " |"});
    for (const PolicyResult& p : r.policies) {
      const DayStats& s = p.days[d];
      const std::string rt = oracle ? ratio(s.reward, oracle->days[d].reward) : std::string();
      Append(&md, {" ", Fixed(s.reward, 1), " / ", rt.empty() ? std::string("-") : rt, " / ",
                   std::to_string(s.tasks), " / ", std::to_string(s.disturbances), " |"});
    }
    md += "\n";
  }
  AtomicWriteFile(JoinPath(dir, "summary.md"), md);
  // tasks.jsonl: every policy's finished tasks, then its dropped and deferred ones, policy by
  // policy, each list in time order.
  std::string tasks;
  for (const PolicyResult& p : r.policies)
    for (const auto* list : {&p.tasks, &p.dropped})
      for (const TaskRecord& t : *list) {
        Json j = t.ToJson();
        j["policy"] = PolicyName(p.policy);
        tasks += j.dump() + "\n";
      }
  AtomicWriteFile(JoinPath(dir, "tasks.jsonl"), tasks);
  // The logged policy's observation log, ground truth and maps.
  io::ObservationLogWriter log(JoinPath(dir, "observations.jsonl"), w.labels);
  for (const io::Observation& ob : r.observations) log.Write(ob);
  log.Close();
  std::string truth;
  for (const Json& t : r.truth) truth += t.dump() + "\n";
  AtomicWriteFile(JoinPath(dir, "truth.jsonl"), truth);
  if (o.binary_maps) {
    WriteBinaryJsonFile(JoinPath(dir, "maps.hsmb"), r.maps);
  } else {
    WriteJsonFile(JoinPath(dir, "maps.json"), r.maps, false);
  }
}

}  // namespace hsm::sim
