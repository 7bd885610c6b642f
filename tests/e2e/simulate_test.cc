// `hsm simulate` on the thesis §4.3 scenario (configs/worlds/thesis-4.3/world.yaml) and
// `hsm plan` on its maps.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "e2e/e2e_util.h"

namespace hsm::e2e {
namespace {

const std::string kWorld = SourceDir() + "/configs/worlds/thesis-4.3/world.yaml";

// The scenario's mapping / planner settings: a weak Dirichlet prior so one day of history
// predicts (the default prior_count 0.5 keeps the forecast entropy near ln 6 after one day), and
// a bonus for requested tasks so the robot delivers a called-for document once the forecast
// says the receiver is awake, despite the -10 disturbance risk of the noisy forecast.
const char kConfig[] =
    "mapping:\n"
    "  historical: {prior_count: 0.05}\n"
    "planner:\n"
    "  request_bonus: 4.0\n"
    "simulate:\n"
    "  entropy_threshold: 1.4\n";

std::vector<Json> Tasks(const std::string& path, const std::string& policy, int day) {
  std::vector<Json> out;
  for (const auto& line : ReadLines(path)) {
    if (line.empty()) continue;
    Json j = Json::parse(line);
    if (j["policy"] == policy && j["day"] == day) out.push_back(j);
  }
  return out;
}

TEST(Simulate, Thesis43Scenario) {
  if (!Exists(kWorld)) GTEST_SKIP() << kWorld << " does not exist yet";
  TempDir tmp;
  const std::string cfg = tmp.path() + "/scenario.yaml", out = tmp.path() + "/out";
  WriteFile(cfg, kConfig);
  const RunResult r = RunHsm({"simulate", "--world", kWorld, "--days", "3", "--config", cfg,
                              "--threads", "2", "--out", out, "--quiet"},
                             tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json s = ReadJson(out + "/summary.json");
  EXPECT_EQ(s["format"], "hsm.simulation");
  const Json& hsm = s["policies"]["hsm"];
  // Day 0: no history, mostly passive (mapping); from day 1 on active all day.
  EXPECT_GT(hsm["days"][0]["passive_ticks"].get<int>(), hsm["days"][0]["active_ticks"].get<int>());
  EXPECT_EQ(hsm["days"][1]["passive_ticks"], 0);
  EXPECT_EQ(hsm["days"][2]["passive_ticks"], 0);
  // Day 1: called by A at 13:00 to take a document to B, who naps until about 13:20: coffee for
  // A first, the document once B is awake, no disturbance of B's nap.
  const std::vector<Json> day1 = Tasks(out + "/tasks.jsonl", "hsm", 1);
  ASSERT_FALSE(day1.empty());
  int coffee_a = -1, doc = -1;
  for (size_t i = 0; i < day1.size(); ++i) {
    if (coffee_a < 0 && day1[i]["task"] == "serve_coffee" && day1[i]["target"] == "A")
      coffee_a = static_cast<int>(i);
    if (doc < 0 && day1[i]["task"] == "deliver_document") doc = static_cast<int>(i);
  }
  ASSERT_GE(coffee_a, 0) << "no coffee for A on day 1";
  ASSERT_GE(doc, 0) << "the document was not delivered on day 1";
  EXPECT_LT(coffee_a, doc);
  EXPECT_EQ(day1[coffee_a]["context"], "concentrating");
  EXPECT_GE(day1[doc]["finish"].get<std::string>(), std::string("13:20"));
  EXPECT_NE(day1[doc]["context"], "napping");
  EXPECT_GT(day1[doc]["reward"].get<double>(), 0);
  EXPECT_TRUE(day1[doc]["requested"].get<bool>());
  // The passive baseline delivers at once, into the nap.
  const std::vector<Json> passive1 = Tasks(out + "/tasks.jsonl", "passive", 1);
  ASSERT_EQ(passive1.size(), 1u);
  EXPECT_EQ(passive1[0]["context"], "napping");
  EXPECT_TRUE(passive1[0]["disturbance"].get<bool>());
  // Ratios: hsm beats both baselines over the three days, the oracle bounds it.
  EXPECT_GT(hsm["total_reward"].get<double>(),
            s["policies"]["passive"]["total_reward"].get<double>());
  EXPECT_GT(hsm["total_reward"].get<double>(),
            s["policies"]["no-history"]["total_reward"].get<double>());
  EXPECT_LE(hsm["ratio_to_oracle"].get<double>(), 1.0);
  // A replay dataset and pictures.
  EXPECT_EQ(ReadLines(out + "/observations.jsonl").size(), 1u + 3 * 120);
  EXPECT_EQ(ReadFile(out + "/snapshots/day001-1400.png").substr(0, 8), kPngSignature);
  EXPECT_EQ(ReadJson(out + "/maps.json")["format"], "hsm.maps");
  const RunResult replay = RunHsm({"map-replay", "--log", out + "/observations.jsonl", "--map",
                                   SourceDir() + "/configs/worlds/thesis-4.3/office.yaml", "--out",
                                   tmp.path() + "/replay", "--quiet"},
                                  tmp.path());
  EXPECT_EQ(replay.exit_code, 0) << replay;

  // One decision from the saved maps at day 3 13:05 with the same call pending.
  const RunResult plan = RunHsm(
      {"plan", "--world", kWorld, "--maps", out + "/maps.json", "--time", "day 3 13:05", "--robot",
       "10,6", "--call", "manager:deliver_document:boss", "--out", tmp.path() + "/plan"},
      tmp.path());
  ASSERT_EQ(plan.exit_code, 0) << plan;
  const Json p = ReadJson(tmp.path() + "/plan/plan.json");
  EXPECT_EQ(p["format"], "hsm.plan");
  // An exploding DFS is refused with the planner's message.
  const RunResult dfs = RunHsm(
      {"plan", "--world", kWorld, "--maps", out + "/maps.json", "--time", "day 3 13:05", "--robot",
       "10,6", "--method", "dfs", "--horizon", "12", "--out", tmp.path() + "/plan2"},
      tmp.path());
  EXPECT_EQ(dfs.exit_code, 2) << dfs;
}

TEST(Simulate, ClearErrors) {
  TempDir tmp;
  const RunResult r = RunHsm(
      {"simulate", "--world", tmp.path() + "/none.yaml", "--out", tmp.path() + "/o"}, tmp.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  if (!Exists(kWorld)) return;
  const RunResult p =
      RunHsm({"simulate", "--world", kWorld, "--policy", "greedy", "--out", tmp.path() + "/o"},
             tmp.path());
  EXPECT_EQ(p.exit_code, 2) << p;
  EXPECT_NE(p.err.find("--policy"), std::string::npos) << p;
}

}  // namespace
}  // namespace hsm::e2e
