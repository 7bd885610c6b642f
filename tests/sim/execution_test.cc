// The robot's execution (execution.h) on a hand-built graph: motion along paths, sensing while
// driving, finishing, waiting and dropping tasks.
#include "hsm/sim/execution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "hsm/sim/seeds.h"
#include "sim/sim_test_util.h"

namespace hsm::sim {
namespace {

using testing::At;
using testing::kConcentrating;
using testing::kPi;

constexpr double kT0 = 8.5 * 3600;  // day 0

// Records what the robot asks; BeforeServe answers with `before_serve`.
struct Recorder : ExecutionHooks {
  Execution* ex = nullptr;
  std::vector<double> decided, before_serve_at;
  std::vector<std::pair<double, uint64_t>> sensed;
  std::vector<geometry::Pose2> sensed_pose;
  std::function<bool(double)> before_serve = [](double) { return true; };
  void Decide(double now) override { decided.push_back(now); }
  bool BeforeServe(double now) override {
    before_serve_at.push_back(now);
    return before_serve(now);
  }
  void SenseWhileDriving(double now, uint64_t stream) override {
    sensed.push_back({now, stream});
    sensed_pose.push_back(ex->pose());
  }
};

struct Fixture {
  World w = testing::HandWorld();
  PlanningGraph g = testing::HandGraph();
  // alice at A (PSL 0) concentrating all morning, bob away.
  std::vector<PersonDay> people = {At(0, kConcentrating, 8 * 3600.0, 9 * 3600.0), PersonDay{}};
  std::vector<CallState> calls;
  DayStats stats;
  Execution ex{w, g, 1200};
  Recorder hooks;
  Fixture() {
    ex.BeginDay(0, &people, &calls, &stats);
    hooks.ex = &ex;
  }
};

planning::Candidate Coffee() {
  planning::Candidate c;
  c.task = "serve_coffee";
  c.target = 1;  // A
  return c;
}

TEST(Execution, ADayStartsAtTheStartWithNothing) {
  Fixture f;
  EXPECT_EQ(f.ex.node(), 0);
  EXPECT_EQ(f.ex.pose().x, 0);
  EXPECT_EQ(f.ex.pose().theta, 0);
  EXPECT_TRUE(f.ex.carried().empty());
  EXPECT_EQ(f.ex.task(), nullptr);
  EXPECT_EQ(f.ex.path_today().size(), 1u);
  // Idle: asked to decide once, then nothing happens until the next tick.
  f.ex.Run(kT0, kT0 + 60, 0, &f.hooks);
  EXPECT_EQ(f.hooks.decided, (std::vector<double>{kT0}));
}

TEST(Execution, GoToMovesThePoseAlongThePath) {
  Fixture f;
  f.ex.SetPrimitives({{"go_to", 1, 20}});  // start -> A: (0, 0), (5, 0), (10, 0)
  f.ex.Run(kT0, kT0 + 7.5, 0, &f.hooks);
  EXPECT_DOUBLE_EQ(f.ex.pose().x, 3.75);  // 7.5 s of 20 s along 10 m
  EXPECT_EQ(f.ex.pose().y, 0);
  EXPECT_EQ(f.ex.pose().theta, 0);
  EXPECT_EQ(f.ex.node(), 0);  // still on the way
  f.ex.Run(kT0 + 7.5, kT0 + 15, 0, &f.hooks);
  EXPECT_DOUBLE_EQ(f.ex.pose().x, 7.5);
  EXPECT_TRUE(f.hooks.decided.empty());
  f.ex.Run(kT0 + 15, kT0 + 30, 0, &f.hooks);
  EXPECT_EQ(f.ex.node(), 1);  // arrived at A, facing its heading
  EXPECT_EQ(f.ex.pose().x, 10);
  EXPECT_EQ(f.ex.pose().theta, kPi / 2);
  EXPECT_EQ(f.hooks.decided, (std::vector<double>{kT0 + 20}));
  ASSERT_EQ(f.ex.path_today().size(), 4u);  // the start, then the path
  EXPECT_EQ(f.ex.path_today()[2], Eigen::Vector2d(5, 0));
  // A -> B: (10, 0), (5, 5), (0, 10); a quarter of the way the heading is along the segment.
  f.ex.SetPrimitives({{"go_to", 2, 40}});
  f.ex.Run(kT0 + 30, kT0 + 40, 0, &f.hooks);
  EXPECT_DOUBLE_EQ(f.ex.pose().x, 7.5);
  EXPECT_DOUBLE_EQ(f.ex.pose().y, 2.5);
  EXPECT_DOUBLE_EQ(f.ex.pose().theta, 3 * kPi / 4);
}

TEST(Execution, DrivingSensesEverySenseIntervalWithItsOwnStreams) {
  Fixture f;
  f.ex.SetPrimitives({{"go_to", 1, 20}, {"observe", 1, 30}});
  f.ex.Run(kT0, kT0 + 10, 4, &f.hooks);
  f.ex.Run(kT0 + 10, kT0 + 20, 4, &f.hooks);
  f.ex.Run(kT0 + 20, kT0 + 30, 4, &f.hooks);  // observing: no looks between the ticks
  const std::vector<std::pair<double, uint64_t>> expected = {{kT0 + 4, kDriveStream},
                                                             {kT0 + 8, kDriveStream + 1},
                                                             {kT0 + 14, kDriveStream},
                                                             {kT0 + 18, kDriveStream + 1}};
  EXPECT_EQ(f.hooks.sensed, expected);
  ASSERT_EQ(f.hooks.sensed_pose.size(), 4u);
  EXPECT_DOUBLE_EQ(f.hooks.sensed_pose[0].x, 2);  // seen from where the robot was
  EXPECT_DOUBLE_EQ(f.hooks.sensed_pose[3].x, 9);
  EXPECT_EQ(f.ex.node(), 1);
}

TEST(Execution, FinishingATaskScoresTheTrueContext) {
  Fixture f;
  f.ex.StartTask(kT0, Coffee(), -1, planning::Mode::kActive);
  ASSERT_NE(f.ex.task(), nullptr);
  // go_to K, fetch_cup, fill_coffee, go_to A, hand_over; coffee picked up leaving K.
  ASSERT_EQ(f.ex.primitives().size(), 5u);
  EXPECT_EQ(f.ex.task()->pickup_at, 3);
  EXPECT_EQ(f.ex.task()->serve_at, 4);
  EXPECT_EQ(f.ex.task()->route, (std::vector<std::string>{"K", "A"}));
  const double to_k = std::sqrt(200.0) / 0.5, prepared = kT0 + to_k + 30;
  f.ex.Run(kT0, kT0 + 200, 0, &f.hooks);
  ASSERT_EQ(f.hooks.before_serve_at.size(), 1u);
  EXPECT_NEAR(f.hooks.before_serve_at[0], prepared + 20, 1e-9);
  ASSERT_EQ(f.ex.finished().size(), 1u);
  const TaskRecord& r = f.ex.finished()[0];
  EXPECT_EQ(r.task, "serve_coffee");
  EXPECT_EQ(r.target, "A");
  EXPECT_EQ(r.person, "alice");
  EXPECT_EQ(r.context, "concentrating");
  EXPECT_EQ(r.reward, f.g.table.Utility("serve_coffee", kConcentrating));
  EXPECT_EQ(r.reward, 8);
  EXPECT_FALSE(r.disturbance);
  EXPECT_FALSE(r.requested);
  EXPECT_EQ(r.mode, "active");
  EXPECT_EQ(r.outcome, "done");
  EXPECT_EQ(r.start_s, kT0);
  EXPECT_NEAR(r.finish_s, prepared + 30, 1e-9);
  EXPECT_EQ(r.item_from, "K");
  EXPECT_NEAR(r.item_from_s, prepared, 1e-9);
  EXPECT_EQ(f.stats.tasks, 1);
  EXPECT_EQ(f.stats.reward, 8);
  EXPECT_EQ(f.stats.disturbances, 0);
  EXPECT_TRUE(f.ex.carried().empty());  // handed over
  EXPECT_EQ(f.ex.task(), nullptr);
  EXPECT_EQ(f.ex.State().last_target, 1);
  EXPECT_EQ(f.ex.State().streak, 1);
  EXPECT_TRUE(f.ex.cooldown().CoolingDown("serve_coffee", 0, r.finish_s + 1199));
  EXPECT_FALSE(f.ex.cooldown().CoolingDown("serve_coffee", 0, r.finish_s + 1200));
  EXPECT_FALSE(f.ex.cooldown().CoolingDown("serve_coffee", 1, r.finish_s));
  EXPECT_EQ(f.hooks.decided.size(), 1u);  // then idle
  // The same target again: the streak grows.
  f.ex.StartTask(kT0 + 300, Coffee(), -1, planning::Mode::kActive);
  f.ex.Run(kT0 + 300, kT0 + 500, 0, &f.hooks);
  EXPECT_EQ(f.ex.State().streak, 2);
}

TEST(Execution, ADocumentForSomeoneAwayStaysCarriedAndTheCallWaits) {
  Fixture f;
  f.calls.push_back({DayCall{kT0, 0, 1, 0, 1, "deliver_document", planning::Priority::kNormal}});
  f.calls[0].received = true;
  planning::Candidate c;
  c.task = "deliver_document";
  c.target = 2;  // bob's B; bob is away
  c.pickup = 1;  // alice's A
  c.requested = true;
  c.item = "document#0.0";
  f.ex.StartTask(kT0, c, 0, planning::Mode::kPassive);
  EXPECT_EQ(f.ex.task()->route, (std::vector<std::string>{"A", "B"}));
  f.ex.Run(kT0, kT0 + 200, 0, &f.hooks);
  ASSERT_EQ(f.ex.finished().size(), 1u);
  const TaskRecord& r = f.ex.finished()[0];
  EXPECT_EQ(r.context, "away");
  EXPECT_EQ(r.person, "");
  EXPECT_EQ(r.reward, 0);
  EXPECT_TRUE(r.requested);
  EXPECT_EQ(r.mode, "passive");
  EXPECT_EQ(r.item_from, "");  // not handed over
  EXPECT_EQ(f.ex.carried(), (std::vector<std::string>{"document#0.0"}));
  EXPECT_FALSE(f.calls[0].done);
  EXPECT_DOUBLE_EQ(f.calls[0].retry_after, r.finish_s + 300);
  EXPECT_EQ(f.stats.calls_served, 0);
  EXPECT_EQ(f.stats.tasks, 1);
}

TEST(Execution, AWaitBeforeServingDelaysTheServeAndAsksAgain) {
  Fixture f;
  int asked = 0;
  f.hooks.before_serve = [&](double) {
    if (asked++ == 0) f.ex.WaitBeforeServing(60);
    return true;
  };
  f.ex.StartTask(kT0, Coffee(), -1, planning::Mode::kActive);
  f.ex.Run(kT0, kT0 + 300, 0, &f.hooks);
  ASSERT_EQ(f.hooks.before_serve_at.size(), 2u);
  EXPECT_NEAR(f.hooks.before_serve_at[1] - f.hooks.before_serve_at[0], 60, 1e-9);
  ASSERT_EQ(f.ex.finished().size(), 1u);
  EXPECT_NEAR(f.ex.finished()[0].finish_s, f.hooks.before_serve_at[1] + 10, 1e-9);
  EXPECT_EQ(f.ex.finished()[0].reward, 8);
}

TEST(Execution, ADroppedTaskIsLoggedWithItsOutcomeAndItemsStayCarried) {
  Fixture f;
  f.hooks.before_serve = [&](double now) {
    f.ex.DropTask(now, "switched");
    return false;
  };
  f.ex.StartTask(kT0, Coffee(), -1, planning::Mode::kActive);
  f.ex.Run(kT0, kT0 + 300, 0, &f.hooks);
  EXPECT_TRUE(f.ex.finished().empty());
  ASSERT_EQ(f.ex.dropped().size(), 1u);
  const TaskRecord& r = f.ex.dropped()[0];
  EXPECT_EQ(r.outcome, "switched");
  EXPECT_EQ(r.person, "alice");
  EXPECT_EQ(r.context, "concentrating");
  EXPECT_EQ(r.reward, 0);
  EXPECT_EQ(f.stats.dropped, 1);
  EXPECT_EQ(f.stats.deferred, 0);
  EXPECT_EQ(f.stats.tasks, 0);
  EXPECT_EQ(f.ex.carried(), (std::vector<std::string>{"coffee"}));
  EXPECT_EQ(f.ex.task(), nullptr);
  // The robot decides again at once, at the target.
  ASSERT_EQ(f.hooks.decided.size(), 1u);
  EXPECT_EQ(f.hooks.decided[0], f.hooks.before_serve_at[0]);
  EXPECT_EQ(f.ex.node(), 1);
  // A deferred call counts as both.
  f.hooks.before_serve = [&](double now) {
    f.ex.DropTask(now, "deferred");
    return false;
  };
  f.ex.StartTask(kT0 + 400, Coffee(), -1, planning::Mode::kActive);
  f.ex.Run(kT0 + 400, kT0 + 500, 0, &f.hooks);
  EXPECT_EQ(f.stats.dropped, 2);
  EXPECT_EQ(f.stats.deferred, 1);
}

}  // namespace
}  // namespace hsm::sim
