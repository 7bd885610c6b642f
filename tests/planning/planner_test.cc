// The service planner (planning/planner.h): DFS and branch and bound agree, the §4.3 scenario,
// the "do not serve one person too long" rule, motion-primitive expansion, caps and errors.
#include "hsm/planning/planner.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/planning/mode.h"
#include "hsm/planning/random_problem.h"

namespace hsm::planning {
namespace {

using hsm::testing::ThrowsWith;

// Probability 0.9 on `context`, the rest spread evenly over the other five office contexts.
Distribution Peaked(const std::string& context, double p = 0.9) {
  const LabelSet labels = LabelSet::OfficeContexts();
  Distribution d(labels.size(), (1 - p) / (labels.size() - 1));
  d[labels.Index(context)] = p;
  return d;
}

// Forecast of `steps` steps: `first` before step `switch_step`, `then` from it on.
Forecast Switching(const std::string& first, const std::string& then, int switch_step,
                   int steps = 12) {
  Forecast f;
  for (int i = 0; i < steps; ++i) f.contexts.push_back(Peaked(i < switch_step ? first : then));
  return f;
}

// §4.3 (Fig. 4-19 / 4-22): the manager at A (concentrating until 13:20, relaxed after) asks the
// robot, standing at A with the document, to bring it to the boss at B (napping, predicted
// concentrating from 13:15). Forecast step 5 min; the robot is slow (0.1 m/s-like travel).
PlanningProblem OfficeScenario() {
  PlanningProblem p;
  p.now_s = 13 * 3600.0;
  p.step_s = 300;
  p.nodes = {"A", "B", "M", "kitchen"};
  //             A     B     M   kitchen
  p.travel_s = {{0, 240, 200, 300}, {240, 0, 250, 300}, {200, 250, 0, 200}, {300, 300, 200, 0}};
  p.robot_node = 0;
  p.carried = {"document"};
  p.forecasts.resize(4);
  p.forecasts[0] = Switching("concentrating", "relaxed", 4);  // relaxed from 13:20
  p.forecasts[1] = Switching("napping", "concentrating", 3);  // awake at 13:15
  p.forecasts[2] = Switching("neutral", "social", 8);         // social from 13:40
  Candidate coffee{"serve_coffee", 0, -1, Priority::kNormal, false, "", "coffee-A"};
  Candidate document{"deliver_document", 1, 0, Priority::kImportant, true, "", "doc-A-B"};
  p.candidates = {document, coffee};
  return p;
}

std::vector<std::string> Tasks(const Plan& plan, const PlanningProblem& p) {
  std::vector<std::string> out;
  for (const PlanStep& s : plan.steps)
    out.push_back(s.candidate < 0 ? "wait"
                                  : p.candidates[s.candidate].task + "@" +
                                        p.nodes[p.candidates[s.candidate].target]);
  return out;
}

TEST(Planner, OfficeScenarioServesCoffeeFirstThenTheDocumentAfterTheBossWakes) {
  const BehaviourTable table = BehaviourTable::Thesis();
  const PlanningProblem p = OfficeScenario();
  for (int horizon = 2; horizon <= 4; ++horizon) {
    SCOPED_TRACE(horizon);
    const Plan dfs = PlanDepthLimitedDfs(p, table, {}, horizon);
    const Plan bnb = PlanBranchAndBound(p, table, {}, horizon);
    EXPECT_EQ(Tasks(dfs, p), (std::vector<std::string>{"serve_coffee@A", "deliver_document@B"}));
    EXPECT_EQ(bnb.sequence, dfs.sequence);
    EXPECT_EQ(bnb.score, dfs.score);
    ASSERT_EQ(dfs.steps.size(), 2u);
    // The document reaches B after 13:12:30 (forecast step 3, concentrating) and earns its 6.
    EXPECT_GT(dfs.steps[1].finish_s, p.now_s + 2.5 * 300);
    EXPECT_GT(dfs.steps[1].expected_utility, 4.5);
    EXPECT_TRUE(dfs.steps[1].may_interrupt);       // important message, concentrating boss
    EXPECT_EQ(dfs.steps[0].volume, Volume::kLow);  // concentrating manager
    // Coffee: to the kitchen (300 s), cup 10 s, coffee 20 s, back (300 s), hand over 10 s.
    EXPECT_DOUBLE_EQ(dfs.steps[0].finish_s - dfs.steps[0].start_s, 640.0);
    ASSERT_EQ(dfs.first_task_primitives.size(), 5u);
    EXPECT_EQ(dfs.first_task_primitives[0].action, "go_to");
    EXPECT_EQ(dfs.first_task_primitives[0].node, 3);
    EXPECT_EQ(dfs.first_task_primitives[2].action, "fill_coffee");
  }
  // Delivering at once (the boss is napping) is a disturbance.
  PlanningProblem now = p;
  now.candidates = {p.candidates[0]};
  PlannerOptions no_wait;
  no_wait.allow_wait = false;
  const Plan at_once = PlanDepthLimitedDfs(now, table, no_wait, 1);
  EXPECT_TRUE(at_once.steps.empty()) << "the empty plan (0) beats a disturbance";
  // With waiting allowed it waits until the boss is awake.
  const Plan waits = PlanBranchAndBound(now, table, {}, 4);
  EXPECT_EQ(Tasks(waits, now), (std::vector<std::string>{"wait", "wait", "deliver_document@B"}));
}

TEST(Planner, DiscountServesNowRatherThanBehindAFreeWait) {
  // One coffee for a person concentrating all hour, the robot carrying coffee at the person:
  // undiscounted, "wait then serve" and "serve now" score the same, so a replanning robot may
  // put it off forever; any discount makes serving now strictly better.
  const BehaviourTable table = BehaviourTable::Thesis();
  PlanningProblem p;
  p.now_s = 9 * 3600.0;
  p.step_s = 60;
  p.nodes = {"A", "kitchen"};
  p.travel_s = {{0, 100}, {100, 0}};
  p.robot_node = 0;
  p.carried = {"coffee"};
  p.forecasts.resize(2);
  p.forecasts[0] = Switching("concentrating", "concentrating", 0, 60);
  p.candidates = {{"serve_coffee", 0, -1, Priority::kNormal, false, "", "coffee-A"}};
  PlannerOptions flat;
  flat.discount_per_hour = 0;
  const Plan a = PlanBranchAndBound(p, table, flat, 3);
  const Plan b = PlanBranchAndBound(p, table, {}, 3);
  // EU: 8 (concentrating 0.9, tired 0.02) - 10 (napping 0.02); served within the first step.
  EXPECT_NEAR(a.score, 8 * 0.92 - 10 * 0.02, 1e-12);
  ASSERT_FALSE(b.steps.empty());
  EXPECT_EQ(b.steps[0].candidate, 0) << "serve first";
  EXPECT_EQ(b.score, a.score);
  EXPECT_EQ(b.steps[0].discount, 1.0);
  // Put off by a wait, the same coffee is worth less.
  PlanningProblem later = p;
  later.forecasts[0] = Switching("neutral", "concentrating", 1, 60);  // worth it from step 1
  const Plan c = PlanBranchAndBound(later, table, {}, 3);
  ASSERT_EQ(c.steps.size(), 2u);
  EXPECT_EQ(c.steps[0].candidate, -1);
  EXPECT_NEAR(c.steps[1].discount, std::pow(0.9, 60.0 / 3600), 1e-15);
  // DFS sees the same discounted terms.
  const Plan d = PlanDepthLimitedDfs(p, table, {}, 3);
  EXPECT_EQ(d.score, b.score);
  EXPECT_EQ(d.sequence, b.sequence);
  PlannerOptions bad;
  bad.discount_per_hour = 1;
  EXPECT_THROW(bad.Check(), ConfigError);
}

TEST(Planner, ConsecutiveRuleChangesThePlanWhenItBinds) {
  const BehaviourTable table = BehaviourTable::Thesis();
  PlanningProblem p = OfficeScenario();
  p.carried.clear();
  p.forecasts[0] = Switching("tired", "tired", 0);
  Candidate coffee{"serve_coffee", 0, -1, Priority::kNormal, false, "", ""};
  Candidate massage{"book_massage", 0, -1, Priority::kNormal, false, "", ""};
  Candidate music{"play_music", 0, -1, Priority::kNormal, false, "", ""};
  Candidate greet{"greeting", 2, -1, Priority::kNormal, false, "", ""};
  p.candidates = {coffee, massage, music, greet};
  PlannerOptions unlimited;
  unlimited.max_consecutive_per_person = 0;
  const Plan free = PlanDepthLimitedDfs(p, table, unlimited, 3);
  for (const PlanStep& s : free.steps) EXPECT_EQ(p.candidates[s.candidate].target, 0);
  ASSERT_EQ(free.steps.size(), 3u);
  PlannerOptions two;
  two.max_consecutive_per_person = 2;
  const Plan dfs = PlanDepthLimitedDfs(p, table, two, 3);
  const Plan bnb = PlanBranchAndBound(p, table, two, 3);
  EXPECT_EQ(dfs.sequence, bnb.sequence);
  EXPECT_EQ(dfs.score, bnb.score);
  EXPECT_LT(dfs.score, free.score);
  ASSERT_EQ(dfs.steps.size(), 3u);
  int in_a_row = 0, worst = 0;
  for (const PlanStep& s : dfs.steps) {
    in_a_row = p.candidates[s.candidate].target == 0 ? in_a_row + 1 : 0;
    worst = std::max(worst, in_a_row);
  }
  EXPECT_LE(worst, 2);
  EXPECT_EQ(p.candidates[dfs.sequence[0]].task == "greeting" ||
                p.candidates[dfs.sequence[1]].task == "greeting" ||
                p.candidates[dfs.sequence[2]].task == "greeting",
            true);
  // The streak carried in from before the decision counts too.
  p.last_target = 0;
  p.streak = 2;
  const Plan after = PlanBranchAndBound(p, table, two, 3);
  ASSERT_FALSE(after.steps.empty());
  EXPECT_EQ(p.candidates[after.steps[0].candidate].task, "greeting");
}

TEST(Planner, DfsAndBranchAndBoundAgreeOnRandomInstances) {
  const BehaviourTable table = BehaviourTable::Thesis();
  int instances = 0;
  int64_t dfs_nodes = 0, bnb_nodes = 0;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    const int candidates = 6 + static_cast<int>(seed % 5);
    const PlanningProblem p = RandomProblem(candidates, seed, table);
    for (int horizon = 1; horizon <= 5; ++horizon) {
      PlannerOptions o;
      o.max_consecutive_per_person = static_cast<int>(seed % 3);  // 0 = off, 1, 2
      o.allow_wait = seed % 4 != 0;
      o.discount_per_hour = seed % 5 == 0 ? 0.0 : 0.1 * (seed % 5);  // thesis sum and discounts
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " horizon " << horizon);
      const Plan dfs = PlanDepthLimitedDfs(p, table, o, horizon);
      const Plan bnb = PlanBranchAndBound(p, table, o, horizon);
      ASSERT_TRUE(bnb.optimal);
      EXPECT_EQ(dfs.score, bnb.score);
      EXPECT_EQ(dfs.sequence, bnb.sequence);
      EXPECT_LE(bnb.expansions, dfs.expansions);
      dfs_nodes += dfs.expansions;
      bnb_nodes += bnb.expansions;
      ++instances;
    }
  }
  EXPECT_EQ(instances, 300);
  EXPECT_LT(bnb_nodes * 10, dfs_nodes);
}

TEST(Planner, BranchAndBoundNeedsFarFewerExpansionsAtHorizonSix) {
  const BehaviourTable table = BehaviourTable::Thesis();
  int64_t dfs_nodes = 0, bnb_nodes = 0;
  for (uint64_t seed = 100; seed < 104; ++seed) {
    const PlanningProblem p = RandomProblem(8, seed, table);
    const Plan dfs = PlanDepthLimitedDfs(p, table, {}, 6);
    const Plan bnb = PlanBranchAndBound(p, table, {}, 6);
    EXPECT_EQ(dfs.score, bnb.score);
    EXPECT_EQ(dfs.sequence, bnb.sequence);
    dfs_nodes += dfs.expansions;
    bnb_nodes += bnb.expansions;
  }
  EXPECT_GE(dfs_nodes, 100 * bnb_nodes) << dfs_nodes << " vs " << bnb_nodes;
}

TEST(Planner, MemoNeverChangesTheResult) {
  const BehaviourTable table = BehaviourTable::Thesis();
  for (uint64_t seed = 200; seed < 215; ++seed) {
    const PlanningProblem p = RandomProblem(9, seed, table);
    PlannerOptions no_memo;
    no_memo.use_memo = false;
    const Plan a = PlanBranchAndBound(p, table, {}, 5);
    const Plan b = PlanBranchAndBound(p, table, no_memo, 5);
    EXPECT_EQ(a.sequence, b.sequence);
    EXPECT_EQ(a.score, b.score);
    EXPECT_LE(a.expansions, b.expansions);
  }
}

TEST(Planner, PlanStepsReplayTheMotionPrimitives) {
  const BehaviourTable table = BehaviourTable::Thesis();
  const PlanningProblem p = RandomProblem(8, 7, table);
  const Plan plan = PlanBranchAndBound(p, table, {}, 4);
  ASSERT_FALSE(plan.steps.empty());
  double score = 0;
  for (const PlanStep& s : plan.steps) {
    EXPECT_GE(s.finish_s, s.start_s);
    EXPECT_DOUBLE_EQ(s.score_term, s.discount * s.success_probability * s.expected_utility);
    EXPECT_LE(s.discount, 1.0);
    EXPECT_GT(s.discount, 0.0);
    score += s.score_term;
  }
  EXPECT_NEAR(score, plan.score, 1e-9);
  for (size_t i = 1; i < plan.steps.size(); ++i)
    EXPECT_EQ(plan.steps[i].start_s, plan.steps[i - 1].finish_s);
  size_t first = 0;
  while (plan.steps[first].candidate < 0) ++first;
  double total = 0;
  for (const MotionPrimitive& m : plan.first_task_primitives) total += m.duration_s;
  EXPECT_NEAR(total, plan.steps[first].finish_s - plan.steps[first].start_s, 1e-2);
  const Json j = PlanToJson(plan, p);
  EXPECT_EQ(j.at("format"), "hsm.plan");
  EXPECT_EQ(j.at("version"), 1);
  EXPECT_EQ(j.at("steps").size(), plan.steps.size());
  EXPECT_EQ(j.at("first_task_motion_primitives").size(), plan.first_task_primitives.size());
}

TEST(Planner, ExpandTaskSkipsTheKitchenWhenCarryingCoffee) {
  const BehaviourTable table = BehaviourTable::Thesis();
  const PlanningProblem p = OfficeScenario();
  const Candidate coffee{"serve_coffee", 1, -1, Priority::kNormal, false, "", ""};
  const auto fetch = ExpandTask(p, table, coffee, 0, {});
  std::vector<std::string> actions;
  for (const auto& m : fetch) actions.push_back(m.action);
  EXPECT_EQ(actions,
            (std::vector<std::string>{"go_to", "fetch_cup", "fill_coffee", "go_to", "hand_over"}));
  EXPECT_EQ(fetch[0].node, 3);  // kitchen
  EXPECT_EQ(fetch[3].node, 1);  // B
  EXPECT_DOUBLE_EQ(fetch[0].duration_s + fetch[3].duration_s, 600.0);
  const auto carry = ExpandTask(p, table, coffee, 0, {"coffee"});
  ASSERT_EQ(carry.size(), 2u);
  EXPECT_EQ(carry[0].action, "go_to");
  EXPECT_EQ(carry[0].node, 1);
  EXPECT_DOUBLE_EQ(carry[0].duration_s, 240.0);
  EXPECT_EQ(carry[1].action, "hand_over");
  // Already at the target with the item: only the hand-over.
  const auto there = ExpandTask(p, table, coffee, 1, {"coffee"});
  ASSERT_EQ(there.size(), 1u);
  // A document is picked up at the sender's node.
  const Candidate doc{"deliver_document", 1, 2, Priority::kNormal, false, "", ""};
  const auto d = ExpandTask(p, table, doc, 0, {});
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].node, 2);
  EXPECT_EQ(d[1].action, "pick_up");
  // The planner uses the same durations: carrying coffee saves the kitchen detour.
  PlanningProblem q = p;
  q.carried = {"coffee"};
  q.candidates = {coffee};
  q.forecasts[1] = Switching("concentrating", "concentrating", 0);
  const Plan plan = PlanBranchAndBound(q, table, {}, 1);
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_DOUBLE_EQ(plan.steps[0].finish_s - plan.steps[0].start_s, 250.0);
}

TEST(Planner, HorizonCapsAreConfigErrors) {
  const BehaviourTable table = BehaviourTable::Thesis();
  const PlanningProblem p = RandomProblem(12, 3, table);
  // 13 moves ^ 8 = 8.2e8 > 5e7.
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { PlanDepthLimitedDfs(p, table, {}, 8); },
                                      {"horizon 8", "dfs_max_sequences"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { PlanBranchAndBound(p, table, {}, 33); },
                                      {"horizon", "[1, 32]"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { PlanBranchAndBound(p, table, {}, 0); }, {"horizon"}));
  PlannerOptions tiny;
  tiny.node_limit = 50;
  const Plan capped = PlanBranchAndBound(p, table, tiny, 6);
  EXPECT_FALSE(capped.optimal);
  EXPECT_LE(capped.expansions, 51);
  EXPECT_TRUE(PlanBranchAndBound(p, table, {}, 6).optimal);
}

TEST(Planner, BadProblemsAreDataErrors) {
  const BehaviourTable table = BehaviourTable::Thesis();
  PlanningProblem p = OfficeScenario();
  p.candidates[0].task = "juggle";
  EXPECT_TRUE(ThrowsWith<DataError>([&] { PlanBranchAndBound(p, table, {}, 2); },
                                    {"unknown task 'juggle'"}));
  p = OfficeScenario();
  p.travel_s[0][1] = -1;
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { PlanBranchAndBound(p, table, {}, 2); }, {"travel_s[0][1]"}));
  p = OfficeScenario();
  p.candidates[1].target = 3;  // the kitchen has no forecast
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { PlanBranchAndBound(p, table, {}, 2); }, {"no context forecast"}));
  p = OfficeScenario();
  p.nodes[3] = "galley";  // serve_coffee needs the kitchen
  EXPECT_TRUE(ThrowsWith<DataError>([&] { PlanBranchAndBound(p, table, {}, 2); }, {"kitchen"}));
  p = OfficeScenario();
  p.forecasts[0].contexts[2][0] += 0.5;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { PlanBranchAndBound(p, table, {}, 2); },
                                    {"forecasts[A].contexts[2]"}));
  PlannerOptions o;
  o.volume_threshold = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { PlanBranchAndBound(OfficeScenario(), table, o, 2); },
                                      {"volume_threshold"}));
}

TEST(Planner, PassiveModeServesOnlyRequests) {
  const BehaviourTable table = BehaviourTable::Thesis();
  PlannerOptions passive;
  passive.requested_only = true;
  const PlanningProblem p = OfficeScenario();
  const Plan plan = PlanBranchAndBound(p, table, passive, 4);
  for (const PlanStep& s : plan.steps) {
    EXPECT_TRUE(s.candidate < 0 || p.candidates[s.candidate].requested);
  }
  EXPECT_EQ(Tasks(plan, p), (std::vector<std::string>{"wait", "wait", "deliver_document@B"}));
}

TEST(Planner, VolumePrefersTheQuietContextWhenPlausible) {
  const BehaviourTable table = BehaviourTable::Thesis();
  PlanningProblem p = OfficeScenario();
  p.carried.clear();
  Distribution d = Peaked("social", 0.7);  // social 0.7 (high), 0.06 each for the others
  p.forecasts[2] = Forecast{{d}, {}};
  p.candidates = {{"serve_snacks", 2, -1, Priority::kNormal, false, "", ""}};
  PlannerOptions o;
  EXPECT_EQ(PlanBranchAndBound(p, table, o, 1).volume, Volume::kHigh);
  d = Peaked("social", 0.6);
  d[3] += 0.2;   // napping 0.28
  d[0] -= 0.04;  // concentrating 0.04
  d[1] -= 0.08;  // tired 0
  d[5] -= 0.08;  // neutral 0
  p.forecasts[2] = Forecast{{d}, {}};
  const Plan plan = PlanBranchAndBound(p, table, o, 1);
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_EQ(plan.volume, Volume::kLow);  // a plausible napper: low, though social is likelier
}

TEST(Mode, EntropyAboveTheThresholdIsPassive) {
  EXPECT_EQ(ChooseMode(1.5, 1.0), Mode::kPassive);
  EXPECT_EQ(ChooseMode(0.4, 1.0), Mode::kActive);
  EXPECT_EQ(ChooseMode(1.0, 1.0), Mode::kActive);
  EXPECT_EQ(ChooseMode(Entropy(Uniform(6)), 1.0), Mode::kPassive);
  EXPECT_STREQ(ModeName(Mode::kActive), "active");
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { ChooseMode(1, -1); }, {"threshold"}));
}

}  // namespace
}  // namespace hsm::planning
