// End-to-end tests of the human-human evidence pipeline: hsm extract groups on small F-formation
// files and (when present) the real group data sets, hsm fit-logistic on its people.csv, and
// hsm map-replay of the evidence with the fitted model; every bad input the issue names.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "e2e/e2e_util.h"

namespace hsm::e2e {
namespace {

const char* kNotSocial = "not-social=concentrating,tired,relaxed,napping,neutral";

class Groups : public HsmTest {
 protected:
  // A small set in centimetres: each frame a facing pair (ids 1, 2) 80 cm apart, a lone person
  // (3) far away facing away, and in odd frames a trio (4, 5, 6) around a centre.
  void WriteSet(const std::string& dir, int frames = 12) const {
    std::filesystem::create_directories(P(dir));
    std::string features, truth;
    for (int t = 1; t <= frames; ++t) {
      const double j = 3.0 * std::sin(t);
      features += "frame " + std::to_string(t) + "\n";
      features += "1 " + std::to_string(100 + j) + " 100 0\n";
      features += "2 " + std::to_string(180 + j) + " 100 3.14159265359\n";
      features += "3 900 900 1.57079632679\n";
      truth += "frame " + std::to_string(t) + "\n1 2\n";
      if (t % 2) {
        const double cx = 400, cy = 400, r = 60;
        for (int k = 0; k < 3; ++k) {
          const double a = 2 * M_PI * k / 3;
          features += std::to_string(4 + k) + " " + std::to_string(cx + r * std::cos(a)) + " " +
                      std::to_string(cy + r * std::sin(a)) + " " +
                      std::to_string(std::fmod(a + M_PI, 2 * M_PI)) + "\n";
        }
        truth += "4 5 6\n";
      }
    }
    WriteFile(P(dir + "/features.txt"), features);
    WriteFile(P(dir + "/groundtruth.txt"), truth);
  }
};

TEST_F(Groups, ExtractWritesEvidenceSamplesAndScoresDetection) {
  WriteSet("data/a");
  WriteSet("data/b", 8);
  const RunResult r = Hsm({"extract", "groups", P("data"), "--out", P("out"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  for (const char* f :
       {"people.csv", "summary.json", "summary.md", "effective-config.json", "VERSION",
        "a/evidence.jsonl", "a/scene.yaml", "a/scene.pgm", "a/groups.jsonl", "b/evidence.jsonl"})
    EXPECT_TRUE(Exists(P(std::string("out/") + f))) << f;
  // people.csv: one row per person and frame (a: 12 x 3 + 6 x 3, b: 8 x 3 + 4 x 3), truth from
  // the annotation.
  const std::vector<std::string> rows = ReadLines(P("out/people.csv"));
  ASSERT_EQ(rows.size(), 1u + 54 + 36);
  EXPECT_EQ(rows[0],
            "sequence,set,t,id,x_m,y_m,theta_rad,nearby,lines,exact,H.mprox,H.ord,H.maxprox,"
            "detected_size,detected_group,truth");
  EXPECT_TRUE(rows[1].rfind("a,a,1,1,", 0) == 0) << rows[1];
  EXPECT_EQ(rows[1].substr(rows[1].rfind(',') + 1), "social");
  EXPECT_EQ(rows[3].substr(rows[3].rfind(',') + 1), "alone");  // person 3
  // The facing pair is near-perfectly detected: its members share a detected group.
  const Json s = ReadJson(P("out/summary.json"));
  EXPECT_EQ(s["format"], "hsm.groups-extract");
  EXPECT_GT(s["pooled_detection"]["t2_3"]["f1"].get<double>(), 0.9);
  // The log replays into a grid map of the scene.
  const RunResult m =
      Hsm({"map-replay", "--log", P("out/a/evidence.jsonl"), "--map", P("out/a/scene.yaml"),
           "--cell-size", "0.5", "--out", P("map"), "--quiet"});
  EXPECT_EQ(m.exit_code, 1);  // no model for H.mprox yet: a clear error
  EXPECT_NE(m.err.find("H.mprox"), std::string::npos) << m;
}

TEST_F(Groups, EvalLeavesOneSetOutOnResampledNoisyCopies) {
  WriteSet("evs/x/a", 6);
  WriteSet("evs/y/b", 6);
  RunResult r = Hsm({"eval", "groups", P("evs"), "--resample", "3", "--heading-noise-deg", "10",
                     "--heading-smoothing", "1", "--threads", "2", "--out", P("ev"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json j = ReadJson(P("ev/groups-eval.json"));
  EXPECT_EQ(j["resample"], 3);
  EXPECT_EQ(j["heading_noise_deg"], 10.0);
  const std::string md = ReadFile(P("ev/groups-eval.md"));
  EXPECT_NE(md.find("resampled 3 times"), std::string::npos) << md.substr(0, 400);
  // The interpolated frames carry no annotation: each held-out set is scored on its 6 recorded
  // frames, 9 ground-truth groups (a pair in each, a trio in every other).
  for (const auto& fold : j["methods"][0]["folds"]) {
    const Json& sc = fold["held_out_score"]["t2_3"];
    EXPECT_EQ(sc["tp"].get<int>() + sc["fn"].get<int>(), 9) << fold.dump();
  }
  r = Hsm({"eval", "groups", P("evs"), "--resample", "0", "--out", P("ev2")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("--resample"), std::string::npos) << r;
  // Noisy copies are extra sets, held out with their recordings.
  r = Hsm({"eval", "groups", P("evs"), "--noisy-copies-deg", "20", "--heading-smoothing", "1",
           "--threads", "2", "--out", P("ev3"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json j3 = ReadJson(P("ev3/groups-eval.json"));
  EXPECT_EQ(j3["sets"], Json({"x", "y", "x+noise20deg", "y+noise20deg"}));
  EXPECT_EQ(j3["noisy_copies_deg"], 20.0);
  ASSERT_EQ(j3["methods"][0]["folds"].size(), 4u);
  EXPECT_EQ(j3["methods"][0]["folds"][2]["held_out"], "x+noise20deg");
  EXPECT_NE(ReadFile(P("ev3/groups-eval.md")).find("held out together with its original"),
            std::string::npos);
  r = Hsm({"eval", "groups", P("evs"), "--noisy-copies-deg", "-5", "--out", P("ev4")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("--noisy-copies-deg"), std::string::npos) << r;
}

TEST_F(Groups, FitLogisticOnPeopleCsvThenReplayWithTheModel) {
  WriteSet("data/a", 30);
  WriteSet("data/b", 20);
  ASSERT_EQ(Hsm({"extract", "groups", P("data"), "--out", P("ev"), "--quiet"}).exit_code, 0);
  // people.csv says "social" or "alone": "alone" is the group of every other context.
  const RunResult f2 =
      Hsm({"fit-logistic", "--csv", P("ev/people.csv"), "--source", "H.mprox", "--source", "H.ord",
           "--source", "H.maxprox", "--group-column", "sequence", "--group",
           "alone=concentrating,tired,relaxed,napping,neutral", "--out", P("fit2"), "--quiet"});
  ASSERT_EQ(f2.exit_code, 0) << f2;
  const Json rep = ReadJson(P("fit2/fit-report.json"));
  EXPECT_EQ(rep["format"], "hsm.fit-logistic-report");
  const Json& mp = rep["sources"]["H.mprox"];
  EXPECT_EQ(mp["split"], "group");
  EXPECT_GT(mp["test"]["accuracy"].get<double>(), 0.9);
  EXPECT_GT(mp["test"]["mean_log_likelihood"].get<double>(),
            mp["test"]["baseline_mean_log_likelihood"].get<double>());
  const Json model = ReadJson(P("fit2/logistic.json"));
  EXPECT_EQ(model["format"], "hsm.logistic");
  // Social (context 4) rises with mprox against the others (context 0 stands for "alone").
  EXPECT_GT(model["sources"]["H.mprox"]["w"][4].get<double>(),
            model["sources"]["H.mprox"]["w"][0].get<double>());
  for (const char* png : {"fit2/reliability-H.mprox.png", "fit2/curves-H.ord.png"})
    EXPECT_EQ(ReadFile(P(png)).substr(0, 8), kPngSignature) << png;
  // map-replay turns the scalar evidence into P(E | C) with the fitted model and scores it.
  WriteFile(P("cfg.yaml"), "mapping:\n  logistic_model: " + P("fit2/logistic.json") + "\n");
  const RunResult m =
      Hsm({"map-replay", "--log", P("ev/a/evidence.jsonl"), "--map", P("ev/a/scene.yaml"),
           "--cell-size", "0.5", "--config", P("cfg.yaml"), "--out", P("map"), "--quiet"});
  ASSERT_EQ(m.exit_code, 0) << m;
  const Json replay = ReadJson(P("map/replay.json"));
  EXPECT_GT(replay["stats"]["scored"].get<long>(), 0) << replay.dump();
  EXPECT_TRUE(Exists(P("map/maps.png")));
}

TEST_F(Groups, FitLogisticRefusesOneClassAndUnknownLabels) {
  WriteFile(P("one.csv"), "truth,H.mprox\nsocial,0.5\nsocial,0.7\n");
  RunResult r = Hsm({"fit-logistic", "--csv", P("one.csv"), "--source", "H.mprox", "--group",
                     kNotSocial, "--allow-absent", "--out", P("o1"), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("at least two classes"), std::string::npos) << r;
  WriteFile(P("bad.csv"), "truth,H.mprox\nsocial,0.5\nzzz,0.7\n");
  r = Hsm(
      {"fit-logistic", "--csv", P("bad.csv"), "--source", "H.mprox", "--out", P("o2"), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("bad.csv:3: sample label 'zzz'"), std::string::npos) << r;
  WriteFile(P("two.csv"), "truth,H.mprox\nsocial,0.5\nneutral,0.7\n");
  r = Hsm(
      {"fit-logistic", "--csv", P("two.csv"), "--source", "H.mprox", "--out", P("o3"), "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r;  // contexts without samples: say how to group them
  EXPECT_NE(r.err.find("--allow-absent"), std::string::npos) << r;
  r = Hsm({"fit-logistic", "--out", P("o4"), "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r;
  WriteFile(P("nan.csv"), "truth,H.mprox\nsocial,nan\nneutral,0.7\n");
  r = Hsm({"fit-logistic", "--csv", P("nan.csv"), "--source", "H.mprox", "--allow-absent", "--out",
           P("o5"), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("nan.csv:2"), std::string::npos) << r;
}

TEST_F(Groups, BadGroupFilesAreClearErrorsOrDocumentedBehaviour) {
  std::filesystem::create_directories(P("dup"));
  WriteFile(P("dup/features.txt"), "frame 1\n1 0 0 0\n1 50 0 3.14\n");
  RunResult r = Hsm({"extract", "groups", P("dup"), "--out", P("o1"), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("features.txt:3"), std::string::npos) << r;
  std::filesystem::create_directories(P("nan"));
  WriteFile(P("nan/features.txt"), "frame 1\n1 nan 0 0\n");
  r = Hsm({"extract", "groups", P("nan"), "--out", P("o2"), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("features.txt:2"), std::string::npos) << r;
  // A ground-truth group naming a person absent from the frame: counted as missed, no crash;
  // a single person: no detected group, evidence 0, but still "social" by the annotation.
  std::filesystem::create_directories(P("miss"));
  WriteFile(P("miss/features.txt"), "frame 1\n1 0 0 0\nframe 2\n1 0 0 0\n2 80 0 3.14159\n");
  WriteFile(P("miss/groundtruth.txt"), "frame 1\n1 7\nframe 2\n1 2\n");
  r = Hsm({"extract", "groups", P("miss"), "--out", P("o3"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json s = ReadJson(P("o3/summary.json"));
  EXPECT_EQ(s["pooled_detection"]["t2_3"]["fn"], 1);
  EXPECT_EQ(s["pooled_detection"]["t2_3"]["tp"], 1);
  const std::vector<std::string> rows = ReadLines(P("o3/people.csv"));
  EXPECT_NE(rows[1].find(",1,1,1,0,0,0,1,-1,social"), std::string::npos) << rows[1];
  // Hundreds of people in one frame: the line cover falls back, the run finishes.
  std::filesystem::create_directories(P("crowd"));
  std::string crowd = "frame 1\n";
  for (int i = 0; i < 400; ++i)
    crowd += std::to_string(i + 1) + " " + std::to_string(37 * (i % 20) + (i % 7)) + " " +
             std::to_string(41 * (i / 20) + (i % 5)) + " " + std::to_string(0.01 * i) + "\n";
  WriteFile(P("crowd/features.txt"), crowd);
  r = Hsm({"extract", "groups", P("crowd"), "--out", P("o4"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(ReadLines(P("o4/people.csv")).size(), 401u);
}

TEST_F(Groups, ObservationLogsGetHAndLEvidenceAndReplayWithTheTable2_1Prior) {
  Generate("office", 3, 1, 2);
  // A monitor on desk_0 facing its user (the person sits at y = 11.6 facing +y) and a sofa.
  WriteFile(P("objects.yaml"),
            "objects:\n  - {class: monitor, x: 3.0, y: 12.1, theta: -1.5708}\n"
            "  - {class: sofa, x: 14.5, y: 4.5}\n");
  RunResult r =
      Hsm({"extract", "groups", P("office/observations.jsonl"), "--map", P("office/office.yaml"),
           "--objects", P("objects.yaml"), "--out", P("ev"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::vector<std::string> in = ReadLines(P("office/observations.jsonl"));
  const std::vector<std::string> out = ReadLines(P("ev/observations.evidence.jsonl"));
  ASSERT_EQ(in.size(), out.size());
  // Every person keeps their S term and gains H.mprox, H.ord, H.maxprox, L.monitor, L.sofa.
  long people = 0, at_desk0 = 0;
  for (size_t i = 1; i < out.size(); ++i) {
    const Json rec = Json::parse(out[i]);
    if (!rec.contains("people")) continue;
    for (const Json& p : rec["people"]) {
      ++people;
      std::vector<std::string> sources;
      for (const Json& e : p["evidence"]) sources.push_back(e["source"]);
      EXPECT_EQ(sources, (std::vector<std::string>{"S", "H.mprox", "H.ord", "H.maxprox",
                                                   "L.monitor", "L.sofa"}))
          << out[i];
      if (p["x"] == 3.0 && p["y"] == 11.6) {
        ++at_desk0;
        EXPECT_GT(p["evidence"][4]["value"].get<double>(), 0.8);  // facing the monitor at 0.5 m
        EXPECT_EQ(p["evidence"][5]["value"].get<double>(), 0.0);  // the sofa is far away
      }
    }
  }
  EXPECT_GT(people, 0);
  EXPECT_GT(at_desk0, 0);
  // The Table 2-1 prior model covers the object sources; a mapping config merges it with a
  // flat model of the H sources, and the log replays.
  const Json prior = ReadJson(P("ev/objects-logistic.json"));
  EXPECT_EQ(prior["sources"]["L.monitor"]["w"][0], 4.0);  // concentrating
  EXPECT_EQ(prior["sources"]["L.monitor"]["w"][4], 0.0);  // social
  WriteFile(P("cfg.yaml"), "mapping:\n  logistic_model: " + P("ev/objects-logistic.json") +
                               "\n  logistic:\n"
                               "    H.mprox: {w: [0, 0, 0, 0, 0, 0], b: [0, 0, 0, 0, 0, 0]}\n"
                               "    H.ord: {w: [0, 0, 0, 0, 0, 0], b: [0, 0, 0, 0, 0, 0]}\n"
                               "    H.maxprox: {w: [0, 0, 0, 0, 0, 0], b: [0, 0, 0, 0, 0, 0]}\n");
  r = Hsm({"map-replay", "--log", P("ev/observations.evidence.jsonl"), "--map",
           P("office/office.yaml"), "--places", P("office/places.yaml"), "--config", P("cfg.yaml"),
           "--out", P("map"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  // Objects without theta of a class with a facing side, and unknown classes, are config errors.
  WriteFile(P("bad.yaml"), "objects:\n  - {class: monitor, x: 1, y: 1}\n");
  r = Hsm({"extract", "groups", P("office/observations.jsonl"), "--objects", P("bad.yaml"), "--out",
           P("ev2"), "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("give its theta"), std::string::npos) << r;
  WriteFile(P("bad2.yaml"), "objects:\n  - {class: spaceship, x: 1, y: 1}\n");
  r = Hsm({"extract", "groups", P("office/observations.jsonl"), "--objects", P("bad2.yaml"),
           "--out", P("ev3"), "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("'spaceship'"), std::string::npos) << r;
}

TEST_F(Groups, RealDataSetsMeanProximityFitsSocialAgainstNotSocial) {
  const std::string data = DataDir() + "/groups";
  if (!Exists(data + "/coffeebreak/seq1/features.txt"))
    GTEST_SKIP() << "real group data not found at " << data << " (set HSM_DATA)";
  const RunResult r = Hsm({"extract", "groups", data, "--out", P("ev"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  // 909 + 898 + 455 + 365 + 375 + 32 + 245 + 900 detections.
  EXPECT_EQ(ReadLines(P("ev/people.csv")).size(), 1u + 4179);
  const RunResult f =
      Hsm({"fit-logistic", "--csv", P("ev/people.csv"), "--source", "H.mprox", "--source",
           "H.maxprox", "--group", "alone=concentrating,tired,relaxed,napping,neutral", "--out",
           P("fit"), "--quiet"});
  ASSERT_EQ(f.exit_code, 0) << f;
  // A stratified held-out quarter. Holding out whole sets instead, GDet's annotation (many people
  // close together in no annotated group) makes every cue look worse than the class frequencies.
  const Json rep = ReadJson(P("fit/fit-report.json"));
  for (const char* src : {"H.mprox", "H.maxprox"}) {
    const Json& mp = rep["sources"][src];
    EXPECT_EQ(mp["split"], "stratified");
    // Measured: mean log-likelihood -0.558 (mprox) and -0.546 (maxprox) against -0.601 for
    // the class frequencies alone.
    EXPECT_GT(mp["test"]["mean_log_likelihood"].get<double>(),
              mp["test"]["baseline_mean_log_likelihood"].get<double>() + 0.02)
        << src;
    EXPECT_LT(mp["test"]["calibration"]["ece"].get<double>(), 0.08) << src;
    const Json w = ReadJson(P("fit/logistic.json"))["sources"][src]["w"];
    EXPECT_GT(w[4].get<double>(), w[0].get<double>()) << src;  // social vs the "alone" group
  }
}

}  // namespace
}  // namespace hsm::e2e
