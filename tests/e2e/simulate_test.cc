// `hsm simulate` on the thesis §4.3 scenario (configs/worlds/thesis-4.3/world.yaml) and
// `hsm plan` on its maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "e2e/e2e_util.h"

namespace hsm::e2e {
namespace {

const std::string kWorld = SourceDir() + "/configs/worlds/thesis-4.3/world.yaml";

// The scenario's own settings (a weak Dirichlet prior so one day of mapping predicts the next).
const std::string kConfig = SourceDir() + "/configs/worlds/thesis-4.3/simulate.yaml";

std::vector<Json> Tasks(const std::string& path, const std::string& policy, int day,
                        bool done_only = true) {
  std::vector<Json> out;
  for (const auto& line : ReadLines(path)) {
    if (line.empty()) continue;
    Json j = Json::parse(line);
    if (j["policy"] == policy && j["day"] == day && (!done_only || j["outcome"] == "done"))
      out.push_back(j);
  }
  std::stable_sort(out.begin(), out.end(), [](const Json& a, const Json& b) {
    return a["finish_s"].get<double>() < b["finish_s"].get<double>();
  });
  return out;
}

// The §4.3 story on day 1 (finished tasks in finish order): coffee for A (concentrating) before
// the document; the document once B is awake (after 13:20, not napping, rewarded); after it a
// snack fetched at K served to the meeting table (C or M) in the first four minutes of the
// 13:40 social block.
struct Story {
  bool coffee_then_document = false;
  bool snack_at_social_start = false;
  std::string why;
};
Story CheckStory(const std::vector<Json>& day1) {
  Story st;
  int coffee_a = -1, doc = -1, snack = -1;
  for (size_t i = 0; i < day1.size(); ++i) {
    const Json& t = day1[i];
    if (coffee_a < 0 && t["task"] == "serve_coffee" && t["target"] == "A" &&
        t["context"] == "concentrating")
      coffee_a = static_cast<int>(i);
    if (doc < 0 && t["task"] == "deliver_document") doc = static_cast<int>(i);
    const std::string fin = t["finish"].get<std::string>();
    if (doc >= 0 && snack < 0 && t["task"] == "serve_snacks" &&
        (t["target"] == "C" || t["target"] == "M") && t["item_from"] == "K" &&
        t["item_from_s"].get<double>() <= t["finish_s"].get<double>() && fin >= "13:40" &&
        fin <= "13:44")
      snack = static_cast<int>(i);
  }
  if (coffee_a < 0) st.why += "no coffee for A; ";
  if (doc < 0) st.why += "no document; ";
  if (doc >= 0) {
    const Json& d = day1[doc];
    st.coffee_then_document =
        coffee_a >= 0 && coffee_a < doc && d["finish"].get<std::string>() >= "13:20" &&
        d["context"] != "napping" && d["reward"].get<double>() > 0 && d["requested"].get<bool>();
    if (!st.coffee_then_document) st.why += "document: " + d.dump() + "; ";
  }
  st.snack_at_social_start = snack >= 0;
  if (snack < 0) st.why += "no snack from K at the table 13:40-13:44 after the document; ";
  return st;
}

TEST(Simulate, Thesis43Scenario) {
  if (!Exists(kWorld)) GTEST_SKIP() << kWorld << " does not exist yet";
  TempDir tmp;
  const std::string out = tmp.path() + "/out";
  const RunResult r = RunHsm({"simulate", "--world", kWorld, "--days", "3", "--config", kConfig,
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
  // Day 1: called by A at 13:00 to take a document to B, who naps until about 13:20.
  const std::vector<Json> day1 = Tasks(out + "/tasks.jsonl", "hsm", 1);
  ASSERT_FALSE(day1.empty());
  const Story story = CheckStory(day1);
  EXPECT_TRUE(story.coffee_then_document) << story.why;
  EXPECT_TRUE(story.snack_at_social_start) << story.why;
  for (const Json& t : day1) EXPECT_FALSE(t["disturbance"].get<bool>()) << t.dump();
  // The passive baseline delivers at once, into the nap.
  const std::vector<Json> passive1 = Tasks(out + "/tasks.jsonl", "passive", 1);
  ASSERT_EQ(passive1.size(), 1u);
  EXPECT_EQ(passive1[0]["context"], "napping");
  EXPECT_TRUE(passive1[0]["disturbance"].get<bool>());
  // Ratios: hsm beats the passive baseline, the oracle bounds it.
  EXPECT_GT(hsm["total_reward"].get<double>(),
            s["policies"]["passive"]["total_reward"].get<double>());
  EXPECT_LE(hsm["ratio_to_oracle"].get<double>(), 1.0);
  // Dropped and deferred tasks are in the task log with their outcome.
  for (const Json& t : Tasks(out + "/tasks.jsonl", "hsm", 1, /*done_only=*/false)) {
    const std::string o = t["outcome"].get<std::string>();
    EXPECT_TRUE(o == "done" || o == "away" || o == "switched" || o == "deferred") << o;
    if (o != "done") {
      EXPECT_EQ(t["reward"].get<double>(), 0.0);
    }
  }
  // A replay dataset and pictures.
  // One record per tick (3 days x 120) plus the looks on arrival at targets, in time order.
  const std::vector<std::string> obs = ReadLines(out + "/observations.jsonl");
  EXPECT_GE(obs.size(), 1u + 3 * 120);
  double last_t = -1;
  for (size_t i = 1; i < obs.size(); ++i) {
    if (obs[i].empty()) continue;
    const double t = Json::parse(obs[i])["t"].get<double>();
    EXPECT_GE(t, last_t) << "line " << i + 1;
    last_t = t;
  }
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

// The story is not an accident of seed 1: over seeds 1-10 it held 9 times each (measured when
// the arrival check was added); fewer than 8 is a regression.
TEST(Simulate, Thesis43StoryAcrossSeeds) {
  TempDir tmp;
  int doc_ok = 0, snack_ok = 0;
  std::string failures;
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string out = tmp.path() + "/s" + std::to_string(seed);
    const RunResult r =
        RunHsm({"simulate", "--world", kWorld, "--days", "2", "--config", kConfig, "--policy",
                "hsm", "--seed", std::to_string(seed), "--no-snapshots", "--out", out, "--quiet"},
               tmp.path());
    ASSERT_EQ(r.exit_code, 0) << r;
    const Story st = CheckStory(Tasks(out + "/tasks.jsonl", "hsm", 1));
    doc_ok += st.coffee_then_document;
    snack_ok += st.snack_at_social_start;
    if (!st.why.empty()) failures += "seed " + std::to_string(seed) + ": " + st.why + "\n";
  }
  EXPECT_GE(doc_ok, 8) << failures;
  EXPECT_GE(snack_ok, 8) << failures;
}

// --map-format binary: the same run writes maps.hsmb instead of maps.json, and a decision
// planned from it equals the one planned from the JSON maps.
TEST(Simulate, BinaryMapsPlanAsJsonMapsDo) {
  TempDir tmp;
  for (const std::string fmt : {"json", "binary"}) {
    const RunResult r =
        RunHsm({"simulate", "--world", kWorld, "--days", "2", "--policy", "hsm", "--no-snapshots",
                "--map-format", fmt, "--out", tmp.path() + "/" + fmt, "--quiet"},
               tmp.path());
    ASSERT_EQ(r.exit_code, 0) << r;
  }
  EXPECT_FALSE(Exists(tmp.path() + "/binary/maps.json"));
  EXPECT_EQ(ReadFile(tmp.path() + "/binary/summary.json"),
            ReadFile(tmp.path() + "/json/summary.json"));
  Json plans[2];
  int k = 0;
  for (const std::string maps : {"json/maps.json", "binary/maps.hsmb"}) {
    const RunResult p = RunHsm(
        {"plan", "--world", kWorld, "--maps", tmp.path() + "/" + maps, "--time", "day 1 13:05",
         "--robot", "10,6", "--out", tmp.path() + "/plan" + std::to_string(k), "--quiet"},
        tmp.path());
    ASSERT_EQ(p.exit_code, 0) << p;
    plans[k] = ReadJson(tmp.path() + "/plan" + std::to_string(k) + "/plan.json");
    plans[k].erase("maps");
    ++k;
  }
  EXPECT_EQ(plans[0], plans[1]);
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
