#include "hsm/planning/random_problem.h"

#include <cmath>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"

namespace hsm::planning {

PlanningProblem RandomProblem(int candidates, uint64_t seed, const BehaviourTable& table,
                              int people) {
  HSM_CHECK(candidates >= 0 && people >= 1, ConfigError, "RandomProblem: bad sizes");
  Rng rng(seed);
  PlanningProblem p;
  p.now_s = 13 * 3600.0;
  p.step_s = 60.0;
  p.nodes.push_back("kitchen");
  for (int i = 0; i < people; ++i) p.nodes.push_back(std::string("p").append(std::to_string(i)));
  const int n = static_cast<int>(p.nodes.size());
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    x[i] = 30.0 * rng.Uniform01();
    y[i] = 20.0 * rng.Uniform01();
  }
  p.travel_s.assign(n, std::vector<double>(n, 0.0));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      if (a != b) p.travel_s[a][b] = std::hypot(x[a] - x[b], y[a] - y[b]) / 0.5;
  const int k = table.labels.size();
  constexpr int kSteps = 31;
  p.forecasts.resize(n);
  for (int i = 1; i < n; ++i) {
    Forecast& f = p.forecasts[i];
    int dominant = static_cast<int>(rng.Uniform01() * k);
    int left = 3 + static_cast<int>(rng.Uniform01() * 10);
    double peak = 0.55 + 0.35 * rng.Uniform01();
    const double presence = 0.6 + 0.4 * rng.Uniform01();
    for (int j = 0; j < kSteps; ++j) {
      if (left-- == 0) {
        dominant = static_cast<int>(rng.Uniform01() * k);
        left = 3 + static_cast<int>(rng.Uniform01() * 10);
        peak = 0.55 + 0.35 * rng.Uniform01();
      }
      Distribution d(k);
      double rest = 0;
      for (int e = 0; e < k; ++e) rest += d[e] = e == dominant ? 0.0 : 0.05 + rng.Uniform01();
      for (int e = 0; e < k; ++e) d[e] = e == dominant ? peak : (1 - peak) * d[e] / rest;
      f.contexts.push_back(d);
      f.presence.push_back(presence);
    }
  }
  std::vector<std::string> names;
  for (const auto& [name, _] : table.tasks) names.push_back(name);
  p.robot_node = static_cast<int>(rng.Uniform01() * n);
  for (int c = 0; c < candidates; ++c) {
    Candidate cand;
    cand.task = names[static_cast<size_t>(rng.Uniform01() * names.size())];
    cand.target = 1 + static_cast<int>(rng.Uniform01() * people);
    const TaskSpec& task = table.Task(cand.task);
    if (task.source == "pickup") {
      cand.pickup = 1 + static_cast<int>(rng.Uniform01() * people);
      cand.item = task.item + "#" + std::to_string(c);
    }
    if (task.is_message())
      cand.priority = static_cast<Priority>(static_cast<int>(rng.Uniform01() * 3));
    cand.requested = rng.Uniform01() < 0.2;
    cand.id = std::string("c").append(std::to_string(c));
    p.candidates.push_back(cand);
  }
  return p;
}

}  // namespace hsm::planning
