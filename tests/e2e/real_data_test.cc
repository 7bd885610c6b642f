// End-to-end tests on the real Aruba timelines ($HSM_DATA/timelines/aruba); skipped, naming the
// missing path, when the data is absent.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "e2e_util.h"

namespace hsm::e2e {
namespace {

const char kPriorInTransition[] = "dirichlet day+week+T-prior";
constexpr long long kArubaScoredMinutes = 106244;

class Aruba : public HsmTest {
 protected:
  void SetUp() override {
    dir_ = DataDir() + "/timelines/aruba";
    for (const char* f : {"activity.min", "location.min", "activity.names", "location.names"}) {
      const std::string path = dir_ + "/" + f;
      if (!Exists(path)) GTEST_SKIP() << "real data absent: " << path << " (set HSM_DATA)";
    }
  }

  // Pooled accuracy per (classifier, variant) of a timeline-report.json; every result must have
  // scored all of Aruba's annotated minutes.
  static std::map<std::pair<std::string, std::string>, double> Accuracies(const Json& report) {
    EXPECT_EQ(report["format"], "hsm.timeline-report");
    std::map<std::pair<std::string, std::string>, double> acc;
    for (const auto& r : report["results"]) {
      EXPECT_EQ(r["scored"], kArubaScoredMinutes) << r.dump();
      acc[{r["classifier"], r["variant"]}] = r["pooled_accuracy"].get<double>();
    }
    return acc;
  }

  // The targets: the classifier alone gives its own accuracy; the Dirichlet maps with
  // their prior in the transition reach >= 0.85 (classifier 0.2) and >= 0.97 (0.8).
  static void ExpectTargets(const std::map<std::pair<std::string, std::string>, double>& acc) {
    ASSERT_TRUE(acc.count({"0.2", "none"}));
    ASSERT_TRUE(acc.count({"0.8", "none"}));
    ASSERT_TRUE(acc.count({"0.2", kPriorInTransition}));
    ASSERT_TRUE(acc.count({"0.8", kPriorInTransition}));
    EXPECT_NEAR(acc.at({"0.2", "none"}), 0.20, 0.01);
    EXPECT_NEAR(acc.at({"0.8", "none"}), 0.80, 0.01);
    EXPECT_GE(acc.at({"0.2", kPriorInTransition}), 0.85);
    EXPECT_GE(acc.at({"0.8", kPriorInTransition}), 0.97);
  }

  std::string dir_;
};

// The command: --variants selects the prior-in-transition Dirichlet variant by name.
TEST_F(Aruba, EvalTimelineSelectedVariantsMeetTheTargets) {
  const RunResult r = Hsm({"eval", "timeline", dir_, "--classifiers", "0.2,0.8", "--variants",
                           std::string("none,") + kPriorInTransition, "--threads", "2", "--out",
                           P("E"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json report = ReadJson(P("E/timeline-report.json"));
  EXPECT_EQ(report["results"].size(), 4u);
  ExpectTargets(Accuracies(report));
}

// The same targets from the default (all variants) run.
TEST_F(Aruba, EvalTimelineAllVariantsMeetTheTargets) {
  const RunResult r = Hsm({"eval", "timeline", dir_, "--classifiers", "0.2,0.8", "--threads", "2",
                           "--out", P("E"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json report = ReadJson(P("E/timeline-report.json"));
  const auto acc = Accuracies(report);
  // Ten fixed variants, "auto" (the defaults: model choice) and its six candidates alone.
  EXPECT_EQ(acc.size(), 2u * 17u);
  ExpectTargets(acc);
  // The defaults choose their model within 0.01 of the best variant, every candidate alone
  // included, and report the choice per place.
  for (const char* c : {"0.2", "0.8"}) {
    double best = 0;
    for (const auto& [key, a] : acc)
      if (key.first == c && key.second != "auto") best = std::max(best, a);
    EXPECT_GE(acc.at({c, "auto"}), best - 0.01) << "classifier " << c;
  }
  for (const auto& r : report["results"]) {
    if (r["variant"] != "auto") continue;
    const Json& mc = r["model_choice"];
    EXPECT_EQ(mc["candidates"].size(), 6u) << mc.dump();
    EXPECT_EQ(mc["cells"].size(), 9u) << mc.dump();  // aruba's locations but Outside
    for (const auto& [place, cell] : mc["cells"].items()) {
      double sum = 0;
      for (double w : cell["weights"]) sum += w;
      EXPECT_NEAR(sum, 1.0, 1e-9) << place;
    }
  }
}

// With independent classifier errors (sampled mode) the defaults' model choice reaches the
// targets the single model misses: >= 0.80 (weak) and >= 0.97 (strong) pooled.
TEST_F(Aruba, SampledModeModelChoiceMeetsTheTargets) {
  const RunResult r =
      Hsm({"eval", "timeline", dir_, "--classifiers", "0.2,0.8", "--classifier-mode", "sampled",
           "--variants", std::string("auto,") + kPriorInTransition, "--threads", "2", "--out",
           P("S"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const auto acc = Accuracies(ReadJson(P("S/timeline-report.json")));
  EXPECT_GE(acc.at({"0.2", "auto"}), 0.80);
  EXPECT_GE(acc.at({"0.8", "auto"}), 0.97);
  EXPECT_GT(acc.at({"0.2", "auto"}), acc.at({"0.2", kPriorInTransition}) + 0.1);
}

TEST_F(Aruba, MapReplayWithTheOfficeMappingHasTheSixOfficeContexts) {
  const RunResult r = Hsm({"map-replay", "--timeline", dir_, "--mapping",
                           SourceDir() + "/datasets/aruba/office-contexts.yaml", "--classifier",
                           "0.8", "--out", P("X"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json maps = ReadJson(P("X/maps.json"));
  EXPECT_EQ(maps["format"], "hsm.maps");
  EXPECT_EQ(maps["options"]["labels"],
            Json(std::vector<std::string>{"concentrating", "tired", "relaxed", "napping", "social",
                                          "neutral"}));
  EXPECT_EQ(maps["places"]["kind"], "named");
  // Every annotated minute (None excluded) is one record.
  EXPECT_EQ(maps["replay"]["records"], kArubaScoredMinutes);
  EXPECT_TRUE(Exists(P("X/replay.json")));
  EXPECT_FALSE(Exists(P("X/maps.png")));
}

// hsm eval anomalies on aruba: planted context and absence anomalies stand out of the real
// routine (ROC AUC >= 0.9); every output is written; a swapped day is reported, whatever it
// scores (aruba's days differ little by weekday).
TEST_F(Aruba, EvalAnomaliesFindsPlantedContextAndAbsence) {
  const RunResult r = Hsm({"eval", "anomalies", dir_, "--threads", "2", "--out", P("A")});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json j = ReadJson(P("A/anomalies.json"));
  EXPECT_EQ(j["format"], "hsm.anomaly-eval");
  EXPECT_EQ(j["test_days"], 28);
  ASSERT_EQ(j["kinds"].size(), 3u);
  std::map<std::string, Json> kinds;
  for (const Json& k : j["kinds"]) kinds[k["kind"]] = k;
  for (const char* k : {"context", "absent"}) {
    EXPECT_GE(kinds[k]["auc"].get<double>(), 0.9) << kinds[k].dump();
    EXPECT_EQ(kinds[k]["units"], 28 * 12);
    EXPECT_GE(kinds[k]["planted"].get<int>(), 10);
    EXPECT_LE(kinds[k]["fpr"].get<double>(), 0.15);
  }
  EXPECT_EQ(kinds["swap"]["units"], 28);
  EXPECT_TRUE(kinds["swap"]["auc"].is_number());
  EXPECT_TRUE(StartsWith(ReadFile(P("A/roc.png")), kPngSignature));
  const auto csv = ReadLines(P("A/anomalies.csv"));
  EXPECT_EQ(csv[0], "kind,day,window,planted,score,minutes");
  EXPECT_EQ(csv.size(), 1u + 28 * 12 * 2 + 28);
  EXPECT_NE(ReadFile(P("A/anomalies.md")).find("| context | 336 |"), std::string::npos);
}

TEST_F(Aruba, EvalAnomaliesRefusesOptionsItCannotUse) {
  RunResult r = Hsm({"eval", "anomalies", dir_, "--window-h", "5", "--out", P("B")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("--window-h must divide 24 hours"), std::string::npos) << r;
  r = Hsm({"eval", "anomalies", dir_, "--test-days", "110", "--out", P("B")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("--test-days must be in 1 .. 105"), std::string::npos) << r;
  r = Hsm({"eval", "anomalies", dir_, "--kinds", "context,party", "--out", P("B")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("unknown kind 'party'"), std::string::npos) << r;
  EXPECT_FALSE(Exists(P("B/anomalies.json")));
}

// hsm eval presence on aruba: a week ahead, hsm's presence map scores a lower Brier score than
// the per-slot frequencies and is calibrated within 0.01; every output is written.
TEST_F(Aruba, EvalPresenceBeatsPerSlotFrequencies) {
  const RunResult r = Hsm({"eval", "presence", dir_, "--threads", "2", "--out", P("P")});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json j = ReadJson(P("P/presence.json"));
  EXPECT_EQ(j["format"], "hsm.presence-eval");
  EXPECT_EQ(j["test_weeks"], 14);
  std::map<std::string, Json> m;
  for (const Json& x : j["models"]) m[x["model"]] = x;
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m["hsm"]["samples"], 14LL * 7 * 1440 * 10);
  EXPECT_LT(m["hsm"]["brier"].get<double>(), m["frequency"]["brier"].get<double>());
  EXPECT_LT(m["hsm"]["ece"].get<double>(), 0.01);
  for (const char* model : {"hsm", "frequency", "fremen"})
    EXPECT_TRUE(StartsWith(ReadFile(P(std::string("P/reliability-presence-") + model + ".png")),
                           kPngSignature))
        << model;
  const RunResult bad = Hsm({"eval", "presence", dir_, "--first-test-week", "16", "--out", P("Q")});
  EXPECT_EQ(bad.exit_code, 2) << bad;
  EXPECT_NE(bad.err.find("--first-test-week must be in 1 .. 15"), std::string::npos) << bad;
}

}  // namespace
}  // namespace hsm::e2e
