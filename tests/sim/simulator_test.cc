// The episode runner on a small office built in code (sim_test_util.h's TwoRoomWorld): two rooms
// joined by a gap in a wall, a PSL in each, a kitchen.
#include "hsm/sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "hsm/grid/ray.h"
#include "sim/sim_test_util.h"

namespace hsm::sim {
namespace {

using testing::kConcentrating;
using testing::kNapping;
using testing::kPi;
using testing::kRelaxed;
using testing::TwoRoomWorld;

// alice at A concentrating all day; bob at B napping until 08:30, relaxed until 08:50, away after.
std::vector<PersonDay> Truth(int /*day*/) {
  PersonDay a, b;
  a.segments = {{8 * 3600.0, 9 * 3600.0, 0, kConcentrating}};
  b.segments = {{8 * 3600.0, 8.5 * 3600.0, 1, kNapping},
                {8.5 * 3600.0, 8 * 3600.0 + 3000, 1, kRelaxed}};
  return {a, b};
}

std::optional<Segment> TruthAt(int person, double t) {
  const auto days = Truth(0);
  const double sod = std::fmod(t, 86400.0);
  for (const Segment& s : days[person].segments)
    if (sod >= s.from_s && sod < s.to_s) return s;
  return std::nullopt;
}

SimulationResult RunSim(const World& w, int days, int threads,
                        std::vector<Policy> policies = {Policy::kHsm, Policy::kPassive,
                                                        Policy::kNoHistory, Policy::kOracle}) {
  SimulationConfig cfg;
  cfg.mapping.labels = w.labels;
  SimulateOptions o;
  o.days = days;
  o.threads = threads;
  o.policies = std::move(policies);
  o.progress = false;
  o.seed = 7;
  return Simulate(w, cfg, o, {}, Truth);
}

// Checks that every pose record of `obs` holds exactly the people in view and line of sight;
// counts the people seen and those present but hidden.
void ExpectSightingsMatchTheView(const World& w, const std::vector<io::Observation>& obs, int* seen,
                                 int* hidden_present) {
  const grid::PlaceSet places = BuildPlanningGraph(w, planning::BehaviourTable::Thesis()).places;
  for (const io::Observation& o : obs) {
    ASSERT_TRUE(o.pose.has_value());
    const auto visible = grid::VisibleCells(w.map, places, *o.pose, o.fov_rad, o.range_m);
    std::set<int> expected;
    for (int p = 0; p < 2; ++p) {
      auto s = TruthAt(p, o.t);
      if (!s) continue;
      if (std::find(visible.begin(), visible.end(), s->psl) != visible.end())
        expected.insert(s->psl);
      else
        ++*hidden_present;
    }
    std::set<int> got;
    for (const auto& po : o.people) got.insert(po.x < 10 ? 0 : 1);
    EXPECT_EQ(got, expected) << "t = " << o.t;
    *seen += static_cast<int>(got.size());
  }
}

TEST(Simulator, SensesOnlyPeopleInViewAndLineOfSight) {
  const World w = TwoRoomWorld();
  const SimulationResult r = RunSim(w, 2, 1, {Policy::kPassive});
  ASSERT_EQ(r.observations.size(), 2u * 60u);  // one pose record per tick
  int hidden_present = 0, seen = 0;
  ExpectSightingsMatchTheView(w, r.observations, &seen, &hidden_present);
  EXPECT_GT(seen, 0);            // the patrol sees people ...
  EXPECT_GT(hidden_present, 0);  // ... and misses those out of view or behind the wall
}

TEST(Simulator, SensesWhileDrivingBetweenTheTicks) {
  World w = TwoRoomWorld();
  const SimulationResult ticks = RunSim(w, 2, 1, {Policy::kPassive});
  w.robot.sense_interval_s = 5;
  const SimulationResult r = RunSim(w, 2, 1, {Policy::kPassive});
  // The tick records, plus one every 5 s of driving.
  ASSERT_GT(r.observations.size(), ticks.observations.size());
  int between = 0;
  std::set<std::pair<double, double>> poses;
  for (const io::Observation& o : r.observations) {
    const double in_tick = std::fmod(o.t - w.day_start_s, w.step_s);
    if (in_tick > 1e-6 && in_tick < w.step_s - 1e-6) ++between;
    poses.insert({o.pose->x, o.pose->y});
  }
  EXPECT_EQ(static_cast<size_t>(between), r.observations.size() - ticks.observations.size());
  EXPECT_GT(poses.size(), ticks.observations.size() / 2);  // from places along the way
  int hidden_present = 0, seen = 0;
  ExpectSightingsMatchTheView(w, r.observations, &seen, &hidden_present);
  EXPECT_GT(seen, 0);
  // Sightings between the ticks are their own sensing draws: still the same for any thread
  // count, and the passive policy's service does not depend on them.
  SimulateOptions o;
  o.days = 2;
  EXPECT_EQ(SimulationSummaryJson(RunSim(w, 2, 2), o).dump(),
            SimulationSummaryJson(RunSim(w, 2, 1), o).dump());
  EXPECT_EQ(r.Find(Policy::kPassive)->days[1].reward, ticks.Find(Policy::kPassive)->days[1].reward);
}

TEST(Simulator, PaysTheTrueContextAtFinish) {
  const World w = TwoRoomWorld();
  const SimulationResult r = RunSim(w, 3, 2);
  const planning::BehaviourTable table = planning::BehaviourTable::Thesis();
  int checked = 0, away = 0;
  for (const PolicyResult& p : r.policies) {
    double total = 0;
    int disturbances = 0;
    for (const TaskRecord& t : p.tasks) {
      const int psl = t.target == "A" ? 0 : 1;
      auto s = TruthAt(psl, t.finish_s);
      if (!s) {
        EXPECT_EQ(t.context, "away");
        EXPECT_EQ(t.reward, 0.0);
        ++away;
      } else {
        EXPECT_EQ(t.context, w.labels.name(s->context)) << t.task << " at " << t.finish_s;
        EXPECT_EQ(t.reward, table.Utility(t.task, s->context)) << t.task;
      }
      EXPECT_EQ(t.disturbance, t.reward < 0);
      EXPECT_LE(t.start_s, t.finish_s);
      total += t.reward;
      disturbances += t.disturbance;
      ++checked;
    }
    double day_total = 0;
    int day_dist = 0;
    for (const DayStats& d : p.days) {
      day_total += d.reward;
      day_dist += d.disturbances;
    }
    EXPECT_DOUBLE_EQ(day_total, total);
    EXPECT_EQ(day_dist, disturbances);
  }
  EXPECT_GT(checked, 10);
}

// TwoRoomWorld with alice asking at 08:00 for a document to be taken to bob (napping until 08:30).
World WithDocumentCall(const std::string& priority = "normal") {
  World w = TwoRoomWorld();
  Call c;
  c.day = 0;
  c.time_s = 8 * 3600.0;
  c.caller = 0;
  c.task = "deliver_document";
  c.to = 1;
  c.priority = priority;
  w.calls = {c};
  return w;
}

TEST(Simulator, PassiveDeliveryToANappingPersonIsADisturbance) {
  const World w = WithDocumentCall();
  const SimulationResult r = RunSim(w, 1, 1, {Policy::kPassive, Policy::kOracle});
  const PolicyResult& passive = *r.Find(Policy::kPassive);
  ASSERT_EQ(passive.tasks.size(), 1u);
  EXPECT_EQ(passive.tasks[0].task, "deliver_document");
  EXPECT_EQ(passive.tasks[0].context, "napping");
  EXPECT_EQ(passive.tasks[0].reward, -10.0);
  EXPECT_EQ(passive.days[0].disturbances, 1);
  EXPECT_EQ(passive.days[0].calls_served, 1);
  // The oracle waits for bob to wake up (08:30) before delivering.
  const PolicyResult& oracle = *r.Find(Policy::kOracle);
  bool delivered = false;
  for (const TaskRecord& t : oracle.tasks)
    if (t.task == "deliver_document") {
      delivered = true;
      EXPECT_EQ(t.context, "relaxed");
      EXPECT_EQ(t.reward, 6.0);
      EXPECT_GE(t.finish_s, 8.5 * 3600.0);
    }
  EXPECT_TRUE(delivered);
  EXPECT_EQ(oracle.days[0].disturbances, 0);
}

TEST(Simulator, ActiveServiceLooksOnArrivalAndDefersADocumentIntoANap) {
  // Important: worth going at once on a uniform belief (only a nap forbids it).
  const World w = WithDocumentCall("important");
  // no-history has no map of bob at 08:00, so it sets off at once; on arrival it sees him napping
  // and puts the document off until he is awake.
  SimulationConfig cfg;
  cfg.mapping.labels = w.labels;
  SimulateOptions o;
  o.days = 1;
  o.policies = {Policy::kNoHistory};
  o.progress = false;
  o.seed = 7;
  const SimulationResult r = Simulate(w, cfg, o, {}, Truth);
  const PolicyResult& nh = *r.Find(Policy::kNoHistory);
  EXPECT_GE(nh.days[0].deferred, 1);
  bool delivered = false;
  for (const TaskRecord& t : nh.tasks)
    if (t.task == "deliver_document") {
      delivered = true;
      EXPECT_EQ(t.context, "relaxed");
      EXPECT_GT(t.reward, 0.0);
      ASSERT_FALSE(t.route.empty());
      EXPECT_EQ(t.route.back(), "B");
    }
  EXPECT_TRUE(delivered);
  for (const TaskRecord& t : nh.dropped) {
    EXPECT_NE(t.outcome, "done");
    if (t.outcome == "deferred") {
      EXPECT_EQ(t.context, "napping");
    }
  }
  // Without the look it delivers into the nap.
  o.arrival_check = false;
  const SimulationResult blind = Simulate(w, cfg, o, {}, Truth);
  const PolicyResult& b = *blind.Find(Policy::kNoHistory);
  EXPECT_EQ(b.days[0].deferred, 0);
  bool disturbed = false;
  for (const TaskRecord& t : b.tasks)
    disturbed |= t.task == "deliver_document" && t.context == "napping" && t.reward < 0;
  EXPECT_TRUE(disturbed);
}

TEST(Simulator, ACallIsContextEvidenceAtTheCallersPsl) {
  World w = TwoRoomWorld();
  w.call_rate_per_hour = 6;  // alice (concentrating) asks for coffee now and then
  const SimulationResult r = RunSim(w, 1, 1, {Policy::kHsm});
  int calls = 0;
  for (const io::Observation& o : r.observations) {
    if (!o.place) continue;
    ASSERT_EQ(o.evidence.size(), 1u);
    EXPECT_EQ(o.evidence[0].source, "call");
    ASSERT_TRUE(o.evidence[0].dist.has_value());
    const Distribution& like = *o.evidence[0].dist;
    if (*o.place != "A") continue;
    ++calls;
    // Coffee is the best task when concentrating or tired: 1 there, 0.1 elsewhere, normalised.
    const double hi = 1 / (2 + 4 * 0.1), lo = 0.1 * hi;
    for (int e = 0; e < w.labels.size(); ++e)
      EXPECT_NEAR(like[e], e == kConcentrating || e == 1 ? hi : lo, 1e-12) << e;
  }
  EXPECT_GT(calls, 0);
}

TEST(Simulator, DeterministicWhateverTheThreadCount) {
  const World w = TwoRoomWorld();
  SimulateOptions o;
  o.days = 3;
  o.seed = 7;
  const std::string one = SimulationSummaryJson(RunSim(w, 3, 1), o).dump();
  const std::string two = SimulationSummaryJson(RunSim(w, 3, 2), o).dump();
  const std::string four = SimulationSummaryJson(RunSim(w, 3, 4), o).dump();
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, four);
}

TEST(Simulator, OracleEarnsAtLeastTheOthersOnAverage) {
  const World w = TwoRoomWorld();
  const SimulationResult r = RunSim(w, 4, 2);
  auto total = [&](Policy p) {
    double s = 0;
    for (const DayStats& d : r.Find(p)->days) s += d.reward;
    return s;
  };
  const double oracle = total(Policy::kOracle);
  EXPECT_GT(oracle, 0);
  EXPECT_GE(oracle, total(Policy::kHsm));
  EXPECT_GE(oracle, total(Policy::kPassive));
  EXPECT_GE(oracle, total(Policy::kNoHistory));
}

TEST(Simulator, OptionsCheckNamesTheField) {
  SimulateOptions o;
  o.horizon = 0;
  try {
    o.Check();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("horizon"), std::string::npos);
  }
  EXPECT_THROW(ParsePolicies("greedy"), UsageError);
  EXPECT_EQ(ParsePolicies("oracle,hsm"), (std::vector<Policy>{Policy::kOracle, Policy::kHsm}));
  EXPECT_THROW(ParsePolicies("hsm,hsm"), UsageError);
  EXPECT_THROW(ParsePolicies("hsm,"), UsageError);
  EXPECT_THROW(ParsePolicies(""), UsageError);
}

}  // namespace
}  // namespace hsm::sim
