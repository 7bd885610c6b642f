// The behaviour table (thesis Table 3-2) and configs/behaviours.yaml.
#include "hsm/planning/behaviour_table.h"

#include <gtest/gtest.h>

#include <string>

#include "common/test_util.h"
#include "hsm/planning/planner.h"

namespace hsm::planning {
namespace {

using hsm::testing::ThrowsWith;

std::string ConfigPath() { return std::string(HSM_SOURCE_DIR) + "/configs/behaviours.yaml"; }

BehaviourTable Parse(const std::string& yaml) {
  const Config c = Config::Parse(yaml, "test.yaml");
  BehaviourTable t = ReadBehaviourTable(c.Child("behaviours"));
  c.Finish();
  return t;
}

TEST(BehaviourTable, HoldsTable3_2) {
  const BehaviourTable t = BehaviourTable::Thesis();
  ASSERT_NO_THROW(t.Check());
  const LabelSet& l = t.labels;
  auto u = [&](const std::string& task, const std::string& ctx) {
    return t.Task(task).utility.count(ctx) ? t.Task(task).utility.at(ctx) : 0.0;
  };
  EXPECT_EQ(u("serve_coffee", "concentrating"), 8);
  EXPECT_EQ(u("serve_coffee", "tired"), 8);
  EXPECT_EQ(u("book_massage", "tired"), 7);
  EXPECT_EQ(u("play_music", "tired"), 6);
  EXPECT_EQ(u("play_music", "relaxed"), 8);
  EXPECT_EQ(u("turn_off_lights", "napping"), 8);
  EXPECT_EQ(u("serve_snacks", "social"), 8);
  EXPECT_EQ(u("report_news", "social"), 7);
  EXPECT_EQ(u("shake_hands", "social"), 6);
  EXPECT_EQ(u("greeting", "neutral"), 3);
  // Exactly those ten non-zero entries (everything else is 0, "not specified").
  int nonzero = 0;
  for (const auto& [name, task] : t.tasks) nonzero += static_cast<int>(task.utility.size());
  EXPECT_EQ(nonzero, 10);
  const std::vector<Volume> volumes = {Volume::kLow, Volume::kLow,  Volume::kMedium,
                                       Volume::kLow, Volume::kHigh, Volume::kMedium};
  const std::vector<Priority> rules = {Priority::kImportant, Priority::kImportant,
                                       Priority::kNormal,    Priority::kEmergent,
                                       Priority::kNormal,    Priority::kNormal};
  for (int e = 0; e < l.size(); ++e) {
    EXPECT_EQ(t.contexts[e].volume, volumes[e]) << l.name(e);
    EXPECT_EQ(t.contexts[e].interrupt, rules[e]) << l.name(e);
  }
  // Coffee: the kitchen, a cup (10 s), coffee (20 s), the hand-over (10 s).
  EXPECT_EQ(t.Task("serve_coffee").source, "kitchen");
  EXPECT_EQ(t.Task("serve_coffee").PrepareSeconds(), 30);
  EXPECT_EQ(t.Task("serve_coffee").ServeSeconds(), 10);
}

TEST(BehaviourTable, InterruptionRulesPerPriority) {
  const BehaviourTable t = BehaviourTable::Thesis();
  const LabelSet& l = t.labels;
  const int conc = l.Index("concentrating"), tired = l.Index("tired"), nap = l.Index("napping");
  const int relaxed = l.Index("relaxed"), social = l.Index("social"), neutral = l.Index("neutral");
  for (int e : {relaxed, social, neutral})
    for (Priority p : {Priority::kNormal, Priority::kImportant, Priority::kEmergent})
      EXPECT_TRUE(t.MayInterrupt(e, p)) << l.name(e);
  for (int e : {conc, tired}) {
    EXPECT_FALSE(t.MayInterrupt(e, Priority::kNormal));
    EXPECT_TRUE(t.MayInterrupt(e, Priority::kImportant));
    EXPECT_TRUE(t.MayInterrupt(e, Priority::kEmergent));
  }
  EXPECT_FALSE(t.MayInterrupt(nap, Priority::kNormal));
  EXPECT_FALSE(t.MayInterrupt(nap, Priority::kImportant));
  EXPECT_TRUE(t.MayInterrupt(nap, Priority::kEmergent));
  // Messages earn 6 where allowed, the penalty where not.
  EXPECT_EQ(t.Utility("deliver_message", conc, Priority::kNormal), -10);
  EXPECT_EQ(t.Utility("deliver_message", conc, Priority::kImportant), 6);
  EXPECT_EQ(t.Utility("deliver_document", nap, Priority::kImportant), -10);
  EXPECT_EQ(t.Utility("deliver_document", nap, Priority::kEmergent), 6);
  EXPECT_EQ(t.Utility("deliver_message", social, Priority::kNormal), 6);
  // Other tasks: a disturbance only where U = 0 and normal messages are not allowed.
  EXPECT_EQ(t.Utility("play_music", nap), -10);
  EXPECT_EQ(t.Utility("serve_coffee", conc), 8);
  EXPECT_EQ(t.Utility("turn_off_lights", nap), 8);
  EXPECT_EQ(t.Utility("greeting", social), 0);  // unwanted but harmless
  EXPECT_EQ(t.Utility("serve_snacks", tired), -10);
}

TEST(BehaviourTable, ConfigFileEqualsTheBuiltInDefaults) {
  const Config c = Config::LoadFile(ConfigPath());
  const BehaviourTable read = ReadBehaviourTable(c.Child("behaviours"));
  const PlannerOptions options = ReadPlannerOptions(c.Child("planner"));
  ASSERT_NO_THROW(c.Finish());
  EXPECT_EQ(read.ToJson().dump(1), BehaviourTable::Thesis().ToJson().dump(1));
  const PlannerOptions def;
  EXPECT_EQ(options.allow_wait, def.allow_wait);
  EXPECT_EQ(options.wait_s, def.wait_s);
  EXPECT_EQ(options.max_consecutive_per_person, def.max_consecutive_per_person);
  EXPECT_EQ(options.requested_only, def.requested_only);
  EXPECT_EQ(options.request_bonus, def.request_bonus);
  EXPECT_EQ(options.volume_threshold, def.volume_threshold);
  EXPECT_EQ(options.interrupt_threshold, def.interrupt_threshold);
  EXPECT_EQ(options.dfs_max_sequences, def.dfs_max_sequences);
  EXPECT_EQ(options.node_limit, def.node_limit);
  EXPECT_EQ(options.use_memo, def.use_memo);
  EXPECT_EQ(options.memo_max_entries, def.memo_max_entries);
  // And Table 3-2's numbers are in the file itself.
  EXPECT_EQ(read.Task("book_massage").utility.at("tired"), 7);
  EXPECT_EQ(read.Task("greeting").utility.at("neutral"), 3);
}

TEST(BehaviourTable, PartialConfigKeepsDefaults) {
  const BehaviourTable t = Parse("behaviours: {disturbance_penalty: -4}\n");
  EXPECT_EQ(t.disturbance_penalty, -4);
  EXPECT_EQ(t.tasks.size(), BehaviourTable::Thesis().tasks.size());
  EXPECT_EQ(t.Utility("play_music", t.labels.Index("napping")), -4);
}

TEST(BehaviourTable, BadConfigsAreConfigErrors) {
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Parse("behaviours: {disturbance_pnalty: -4}\n"); },
                                      {"disturbance_pnalty", "unknown key"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        Parse(
            "behaviours:\n  tasks:\n    t: {utility: {sleepy: 3}, serve: [{action: a, "
            "duration_s: 1}]}\n");
      },
      {"utility.sleepy", "unknown context"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        Parse(
            "behaviours:\n  tasks:\n    t: {utility: {tired: 3}, serve: [{action: a, "
            "duration_s: -1}]}\n");
      },
      {"duration_s", ">= 0"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        Parse(
            "behaviours:\n  tasks:\n    t: {utility: {tired: 3}, serve: [{action: a, "
            "duration_s: 1, speed: 2}]}\n");
      },
      {"speed", "unknown key"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { Parse("behaviours:\n  contexts:\n    dozing: {volume: low, interrupt: normal}\n"); },
      {"dozing", "unknown context"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { Parse("behaviours:\n  contexts:\n    napping: {volume: low, interrupt: normal}\n"); },
      {"concentrating", "missing context row"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        Parse("behaviours:\n  contexts:\n    concentrating: {volume: loud, interrupt: normal}\n");
      },
      {"volume", "loud"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Parse("behaviours: {disturbance_penalty: 3}\n"); },
                                      {"disturbance_penalty", "<= 0"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        const Config c = Config::Parse("planner: {max_consecutive_per_person: -1}\n", "x.yaml");
        ReadPlannerOptions(c.Child("planner"));
      },
      {"max_consecutive_per_person"}));
}

}  // namespace
}  // namespace hsm::planning
