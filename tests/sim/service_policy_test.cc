// The service decisions (service_policy.h) on a hand-built graph: calls as evidence, the mode
// switch, the oracle's forecasts, passive and active decisions and the arrival check.
#include "hsm/sim/service_policy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hsm/mapping/replay.h"
#include "sim/sim_test_util.h"

namespace hsm::sim {
namespace {

using planning::Mode;
using testing::At;
using testing::kConcentrating;
using testing::kNapping;
using testing::kRelaxed;
using testing::kTired;

constexpr double kT0 = 8.5 * 3600;  // day 0
const double kLnK = std::log(6.0);

DayCall SelfCall(const std::string& task, int who) {
  DayCall c;
  c.caller = c.receiver = who;
  c.pickup_psl = c.target_psl = who;
  c.task = task;
  return c;
}

TEST(CallLikelihood, OneWhereTheTaskIsBestTheFloorElsewhere) {
  const planning::BehaviourTable t = planning::BehaviourTable::Thesis();
  // Coffee is the best task when concentrating or tired.
  const auto coffee = CallLikelihood(t, SelfCall("serve_coffee", 0), 0.1);
  ASSERT_TRUE(coffee.has_value());
  const double hi = 1 / (2 + 4 * 0.1), lo = 0.1 * hi;
  for (int e = 0; e < 6; ++e)
    EXPECT_NEAR((*coffee)[e], e == kConcentrating || e == kTired ? hi : lo, 1e-15) << e;
  const auto greeting = CallLikelihood(t, SelfCall("greeting", 0), 0.5);
  ASSERT_TRUE(greeting.has_value());
  EXPECT_NEAR((*greeting)[testing::kNeutral], 1 / 3.5, 1e-15);
  EXPECT_NEAR((*greeting)[kRelaxed], 0.5 / 3.5, 1e-15);
  // No evidence: a task best nowhere (snacks beat handshakes at a social person), calls for
  // someone else, message tasks, a floor of 1.
  EXPECT_FALSE(CallLikelihood(t, SelfCall("shake_hands", 0), 0.1).has_value());
  DayCall for_bob = SelfCall("serve_coffee", 0);
  for_bob.receiver = 1;
  EXPECT_FALSE(CallLikelihood(t, for_bob, 0.1).has_value());
  EXPECT_FALSE(CallLikelihood(t, SelfCall("deliver_message", 0), 0.1).has_value());
  EXPECT_FALSE(CallLikelihood(t, SelfCall("serve_coffee", 0), 1.0).has_value());
}

// A policy over HandGraph with its own (empty) map; the truth: alice at A concentrating all
// morning, bob at B napping until kT0 + 120 s, then relaxed.
struct Fixture {
  World w = testing::HandWorld();
  PlanningGraph g = testing::HandGraph();
  SimulateOptions o;
  planning::PlannerOptions planner;
  mapping::MappingOptions mapping;
  mapping::ContextMapper mapper{mapping};
  mapping::Replayer replayer{&mapper, &g.places, nullptr};
  PresenceHistory presence{2, o, true, w.day_end_s};
  std::vector<PersonDay> people;
  RepeatCooldown cooldown{1200};
  std::unique_ptr<ServicePolicy> policy;

  explicit Fixture(Policy p) {
    PersonDay bob;
    bob.segments = {{8 * 3600.0, kT0 + 120, 1, kNapping}, {kT0 + 120, 9 * 3600.0, 1, kRelaxed}};
    people = {At(0, kConcentrating, 8 * 3600.0, 9 * 3600.0), bob};
    Reset(p);
  }
  void Reset(Policy p) {
    policy = std::make_unique<ServicePolicy>(p, w, g, o, planner, mapper, 60.0, presence);
    policy->BeginDay(0, &people);
    presence.BeginDay(0);
  }
  // A confident detection of `context` at PSL `psl` fused into the map at t.
  void See(int psl, int context, double t) {
    io::Observation ob;
    ob.t = t;
    ob.place = g.places.Name(psl);
    Distribution d(6, 0.02);
    d[context] = 0.9;
    ob.evidence.push_back({"S", d, std::nullopt});
    replayer.Apply(ob, "test");
  }
};

TEST(ServicePolicy, PoliciesOtherThanHsmHaveAFixedMode) {
  Fixture f(Policy::kPassive);
  EXPECT_EQ(f.policy->UpdateMode(kT0), Mode::kPassive);
  f.Reset(Policy::kNoHistory);
  EXPECT_EQ(f.policy->UpdateMode(kT0), Mode::kActive);
  f.Reset(Policy::kOracle);
  EXPECT_EQ(f.policy->UpdateMode(kT0), Mode::kActive);
  EXPECT_EQ(f.policy->mode(), Mode::kActive);
}

TEST(ServicePolicy, TheEntropyThresholdFlipsTheMode) {
  Fixture f(Policy::kHsm);
  f.o.mode_entropy = "instant";
  // Nothing known: ln K per PSL, above 1.2 nats.
  EXPECT_EQ(f.policy->PslEntropy(0, kT0), kLnK);
  EXPECT_EQ(f.policy->MeanEntropy(kT0), kLnK);
  EXPECT_EQ(f.policy->UpdateMode(kT0), Mode::kPassive);
  f.o.entropy_threshold = 1.8;
  EXPECT_EQ(f.policy->UpdateMode(kT0), Mode::kActive);
  // A confident look at A: its entropy drops, B's stays ln K; the mean is theirs.
  f.See(0, kConcentrating, kT0);
  std::vector<double> p(6);
  ASSERT_TRUE(f.mapper.Predict(0, kT0, 0, p));
  const double a = Entropy(p);
  EXPECT_LT(a, 1.0);
  EXPECT_EQ(f.policy->PslEntropy(0, kT0), a);
  EXPECT_EQ(f.policy->PslEntropy(1, kT0), kLnK);
  EXPECT_EQ(f.policy->MeanEntropy(kT0), (a + kLnK) / 2);
  f.o.entropy_threshold = (a + (a + kLnK) / 2) / 2;  // between A's entropy and the mean
  EXPECT_EQ(f.policy->UpdateMode(kT0), Mode::kPassive);
  // "local" (per PSL, of the forecast): active, and confident at A only, when A's entropy is
  // below the threshold even though the mean is above it.
  f.o.mode_entropy = "local";
  const double a_forecast = f.policy->PslEntropy(0, kT0);
  EXPECT_GT(a_forecast, a);  // the prediction fades towards the stationary distribution
  EXPECT_LT(a_forecast, kLnK);
  f.o.entropy_threshold = (a_forecast + (a_forecast + kLnK) / 2) / 2;
  EXPECT_LT(f.o.entropy_threshold, f.policy->MeanEntropy(kT0));
  EXPECT_EQ(f.policy->UpdateMode(kT0), Mode::kActive);
  EXPECT_EQ(f.policy->confident(), (std::vector<char>{1, 0}));
  f.o.entropy_threshold = a_forecast;  // strictly below is needed
  EXPECT_EQ(f.policy->UpdateMode(kT0), Mode::kPassive);
  EXPECT_EQ(f.policy->confident(), (std::vector<char>{0, 0}));
}

TEST(ServicePolicy, TheForecastEntropyAveragesFiveStepsOfTheWindowUntilTheDayEnds) {
  Fixture f(Policy::kHsm);
  f.See(0, kConcentrating, kT0);
  f.o.forecast_window_s = 1200;  // 20 steps: 0, 5, 10, 15, 20
  std::vector<double> p(6);
  double sum = 0;
  for (int st : {0, 5, 10, 15, 20}) {
    ASSERT_TRUE(f.mapper.Predict(0, kT0, st, p));
    sum += Entropy(p);
  }
  EXPECT_EQ(f.policy->PslEntropy(0, kT0), sum / 5);
  // 90 s before the day ends: one step left, steps 0, 0, 0, 0, 1.
  const double late = 9 * 3600.0 - 90;
  sum = 0;
  for (int st : {0, 0, 0, 0, 1}) {
    ASSERT_TRUE(f.mapper.Predict(0, late, st, p));
    sum += Entropy(p);
  }
  EXPECT_EQ(f.policy->PslEntropy(0, late), sum / 5);
  // At the end of the day only the instant map counts.
  ASSERT_TRUE(f.mapper.Predict(0, 9 * 3600.0, 0, p));
  EXPECT_EQ(f.policy->PslEntropy(0, 9 * 3600.0), Entropy(p));
}

TEST(ServicePolicy, PassiveServiceTakesThePendingCallsInOrder) {
  Fixture f(Policy::kPassive);
  f.policy->UpdateMode(kT0);
  std::vector<CallState> calls(3);
  calls[0].call = SelfCall("serve_coffee", 0);
  calls[1].call = SelfCall("deliver_document", 0);
  calls[1].call.receiver = 1;
  calls[1].call.target_psl = 1;
  calls[2].call = SelfCall("turn_off_lights", 1);
  for (CallState& c : calls) c.received = true;
  calls[0].retry_after = kT0 + 60;  // deferred
  const RobotState robot;
  Decision d = f.policy->Decide(kT0, robot, calls, f.cooldown);
  ASSERT_EQ(d.kind, Decision::Kind::kTask);
  EXPECT_EQ(d.call, 1);
  EXPECT_EQ(d.task.task, "deliver_document");
  EXPECT_EQ(d.task.target, 2);  // B
  EXPECT_EQ(d.task.pickup, 1);  // A
  EXPECT_TRUE(d.task.requested);
  EXPECT_EQ(d.task.item, "document#0.1");
  EXPECT_EQ(d.task.id, "call 1");
  calls[1].done = true;
  d = f.policy->Decide(kT0, robot, calls, f.cooldown);
  ASSERT_EQ(d.kind, Decision::Kind::kTask);
  EXPECT_EQ(d.call, 2);
  EXPECT_EQ(d.task.item, "");  // no pickup item
  d = f.policy->Decide(kT0 + 60, robot, calls, f.cooldown);
  EXPECT_EQ(d.call, 0);  // the deferred call is due again
  std::vector<int> call_of;
  EXPECT_EQ(f.policy->Requested(kT0 + 60, calls, &call_of).size(), 2u);
  EXPECT_EQ(call_of, (std::vector<int>{0, 2}));
  calls[0].done = calls[2].done = true;
  EXPECT_EQ(f.policy->Decide(kT0 + 60, robot, calls, f.cooldown).kind, Decision::Kind::kPatrol);
}

TEST(ServicePolicy, TheOraclesForecastIsTheTruth) {
  Fixture f(Policy::kOracle);
  RobotState robot;
  robot.node = 3;
  robot.carried = {"coffee"};
  const planning::PlanningProblem p = f.policy->Problem(kT0, robot);
  EXPECT_EQ(p.robot_node, 3);
  EXPECT_EQ(p.carried, robot.carried);
  EXPECT_EQ(p.step_s, 60);
  ASSERT_EQ(p.forecasts.size(), 4u);
  EXPECT_TRUE(p.forecasts[0].contexts.empty());  // start
  EXPECT_TRUE(p.forecasts[3].contexts.empty());  // K
  const planning::Forecast& a = p.forecasts[1];
  ASSERT_EQ(a.contexts.size(), 61u);  // an hour at 60 s
  EXPECT_EQ(a.contexts[0], (Distribution{1, 0, 0, 0, 0, 0}));
  EXPECT_EQ(a.presence[29], 1.0);
  EXPECT_EQ(a.presence[30], 0.0);  // 09:00: the day is over
  EXPECT_EQ(a.contexts[30], Distribution(6, 1.0 / 6));
  const planning::Forecast& b = p.forecasts[2];
  EXPECT_EQ(b.contexts[1][kNapping], 1.0);
  EXPECT_EQ(b.contexts[2][kRelaxed], 1.0);  // bob wakes up at kT0 + 120 s
}

TEST(ServicePolicy, ActiveServicePlansAndSkipsPairsCoolingDown) {
  Fixture f(Policy::kOracle);
  f.policy->UpdateMode(kT0);
  f.people[1] = PersonDay{};  // bob away: only alice's coffee is worth it
  const std::vector<CallState> none;
  Decision d = f.policy->Decide(kT0, RobotState{}, none, f.cooldown);
  ASSERT_EQ(d.kind, Decision::Kind::kTask);
  EXPECT_EQ(d.task.task, "serve_coffee");
  EXPECT_EQ(d.task.target, 1);
  EXPECT_FALSE(d.task.requested);
  EXPECT_EQ(d.call, -1);
  f.cooldown.Record("serve_coffee", 0, kT0 - 60);
  EXPECT_EQ(f.policy->Decide(kT0, RobotState{}, none, f.cooldown).kind, Decision::Kind::kPatrol);
  // A requested task comes with its call.
  std::vector<CallState> calls(1);
  calls[0].call = SelfCall("greeting", 0);
  calls[0].received = true;
  f.people[0] = At(0, testing::kNeutral, 8 * 3600.0, 9 * 3600.0);
  d = f.policy->Decide(kT0, RobotState{}, calls, f.cooldown);
  ASSERT_EQ(d.kind, Decision::Kind::kTask);
  EXPECT_EQ(d.task.task, "greeting");
  EXPECT_TRUE(d.task.requested);
  EXPECT_EQ(d.call, 0);
}

TaskInProgress Doing(const std::string& task, int psl, int call = -1) {
  TaskInProgress t;
  t.cand.task = task;
  t.cand.target = 1 + psl;
  t.cand.requested = call >= 0;
  t.call = call;
  t.mode = Mode::kActive;
  return t;
}

TEST(ServicePolicy, OnArrivalServesWaitsOrDrops) {
  Fixture f(Policy::kOracle);
  const std::vector<std::string> nothing;
  EXPECT_EQ(f.policy->OnArrival(kT0, Doing("serve_coffee", 0), true, nothing, f.cooldown),
            ArrivalVerdict::kServe);
  EXPECT_EQ(f.policy->OnArrival(kT0, Doing("serve_coffee", 0), false, nothing, f.cooldown),
            ArrivalVerdict::kAway);
  // Music for bob, napping for two more minutes: wait (arrival_wait_s 180 s), unless the wait
  // allowed is shorter.
  EXPECT_EQ(f.policy->OnArrival(kT0, Doing("play_music", 1), true, nothing, f.cooldown),
            ArrivalVerdict::kWait);
  TaskInProgress waited = Doing("play_music", 1);
  waited.waited_s = 120;  // one more step allowed: still napping then
  EXPECT_EQ(f.policy->OnArrival(kT0, waited, true, nothing, f.cooldown), ArrivalVerdict::kSwitched);
  // A document (a call) into the nap is deferred; with nobody seen it goes on as asked.
  EXPECT_EQ(f.policy->OnArrival(kT0, Doing("deliver_document", 1, 0), true, nothing, f.cooldown),
            ArrivalVerdict::kDefer);
  EXPECT_EQ(f.policy->OnArrival(kT0, Doing("deliver_document", 1, 0), false, nothing, f.cooldown),
            ArrivalVerdict::kServe);
}

TEST(ServicePolicy, OnArrivalSwitchesWhenACarriedItemServesBetter) {
  Fixture f(Policy::kOracle);
  f.people[0] = At(0, kTired, 8 * 3600.0, 9 * 3600.0);  // massage 7, coffee 8, music 6
  f.o.arrival_switch_margin = 0.5;
  const std::vector<std::string> coffee = {"coffee"}, nothing;
  EXPECT_EQ(f.policy->OnArrival(kT0, Doing("book_massage", 0), true, nothing, f.cooldown),
            ArrivalVerdict::kServe);  // 7 + 0.5 >= music's 6
  EXPECT_EQ(f.policy->OnArrival(kT0, Doing("book_massage", 0), true, coffee, f.cooldown),
            ArrivalVerdict::kSwitched);  // 7 + 0.5 < coffee's 8
  f.o.arrival_switch_margin = 1;
  EXPECT_EQ(f.policy->OnArrival(kT0, Doing("book_massage", 0), true, coffee, f.cooldown),
            ArrivalVerdict::kServe);
  f.o.arrival_switch_margin = 0.5;
  f.cooldown.Record("serve_coffee", 0, kT0 - 60);  // coffee just served: not an option
  EXPECT_EQ(f.policy->OnArrival(kT0, Doing("book_massage", 0), true, coffee, f.cooldown),
            ArrivalVerdict::kServe);
}

}  // namespace
}  // namespace hsm::sim
