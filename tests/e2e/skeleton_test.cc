// End-to-end tests of the skeleton pipeline: hsm extract skeleton, hsm train skeleton and hsm
// classify, on small generated KARD-layout files, the CAD-60 example and (when present) the real
// Florence data; and every bad input the issue names.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "e2e/e2e_util.h"

namespace hsm::e2e {
namespace {

struct Joint3 {
  double x, y, z;
};

// One KARD-layout frame (15 lines "x y z", KARD's joint order with its mirrored sides) of a
// person standing 2.5 m from the sensor, `hand` being the anatomical left hand, torso at x0.
std::string KardFrame(Joint3 hand, double x0, double noise) {
  // Anatomical joints: left = smaller x.
  const Joint3 head{x0, 600, 2500}, neck{x0, 450, 2500}, torso{x0, 150, 2500};
  const Joint3 ls{x0 - 180, 450, 2500}, le{x0 - 200, 150, 2500};
  const Joint3 rs{x0 + 180, 450, 2500}, re{x0 + 200, 150, 2500}, rh{x0 + 200, -150, 2480};
  const Joint3 lhip{x0 - 100, -50, 2500}, lk{x0 - 100, -500, 2500}, lf{x0 - 100, -940, 2500};
  const Joint3 rhip{x0 + 100, -50, 2500}, rk{x0 + 100, -500, 2500}, rf{x0 + 100, -940, 2500};
  const Joint3 lh{x0 + hand.x, hand.y, hand.z};
  // KARD order: head, neck, "right" shoulder/elbow/hand (= anatomical left), "left" ones
  // (= anatomical right), torso, "right" hip/knee/foot (= left), "left" hip/knee/foot.
  const Joint3 order[15] = {head, neck, ls, le, lh, rs, re, rh, torso, lhip, lk, lf, rhip, rk, rf};
  std::string s;
  char line[96];
  for (const Joint3& j : order) {
    std::snprintf(line, sizeof line, "%.5f %.5f %.5f\n", j.x + noise, j.y - noise, j.z + noise);
    s += line;
  }
  return s;
}

class Skeleton : public HsmTest {
 protected:
  // A KARD-layout folder: persons s01..s<persons>, activities 15 phone call (hand at the ear),
  // 16 drink (hand in front of the mouth), 14 walk (hands down, moving), two repetitions each.
  // drink_persons limits drink to the first persons.
  void WriteKard(const std::string& dir, int persons, int drink_persons = 99) const {
    std::filesystem::create_directories(P(dir));
    for (int p = 1; p <= persons; ++p) {
      for (int a : {14, 15, 16}) {
        if (a == 16 && p > drink_persons) continue;
        for (int e = 1; e <= 2; ++e) {
          std::string text;
          for (int f = 0; f < 40; ++f) {
            const double noise = 3.0 * std::sin(0.7 * f + p + e) + p;
            Joint3 hand{-200, -150, 2480};  // down
            double x0 = 0;
            if (a == 15) hand = {-150, 620, 2480};  // at the ear
            if (a == 16) hand = {-40, 520, 2300};   // at the mouth, in front
            if (a == 14) x0 = 400.0 * f / 30.0;     // walking sideways
            text += KardFrame(hand, x0, noise);
          }
          char name[64];
          std::snprintf(name, sizeof name, "/a%02d_s%02d_e%02d_realworld.txt", a, p, e);
          WriteFile(P(dir) + name, text);
        }
      }
    }
  }
  std::string KardMapping() const { return SourceDir() + "/datasets/kard/office-contexts.yaml"; }
  // A config with a small grid, so training is fast.
  std::string FastConfig() const {
    WriteFile(P("fast.yaml"),
              "skeleton_train:\n  grid: {c: [1, 10], gamma: [0.1, 1]}\n  inner_folds: 2\n"
              "  calibration_folds: 3\n  frame_stride: 2\n  lfo_repeats: 3\n");
    return P("fast.yaml");
  }
};

// A training killed with SIGKILL at any moment: its re-run gives the uninterrupted run's outputs
// byte for byte (timings aside), and no file under a final name is ever partial.
TEST_F(Skeleton, AKilledTrainingRerunsToIdenticalOutputs) {
  WriteKard("kard", 3);
  ASSERT_EQ(Hsm({"extract", "skeleton", P("kard"), "--format", "kard", "--out", P("x"), "--quiet"})
                .exit_code,
            0);
  ExpectKilledRunsRerunIdentically(
      {"train", "skeleton", P("x/features.csv"), "--mapping", KardMapping(), "--protocol", "all",
       "--config", FastConfig(), "--title", "synthetic", "--threads", "2", "--out", P("m"),
       "--quiet"},
      P("m"), {"timing.json"});
}

TEST_F(Skeleton, ExtractTrainClassifyReplay) {
  WriteKard("kard", 3);
  RunResult r = Hsm({"extract", "skeleton", P("kard"), "--format", "kard", "--out", P("x")});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.err.find("18 sequences, 720 frames"), std::string::npos) << r;
  const auto lines = ReadLines(P("x/features.csv"));
  ASSERT_EQ(lines.size(), 721u);
  EXPECT_EQ(lines[0].rfind("sequence,person,activity,frame,time_s,valid,posture", 0), 0u);
  EXPECT_EQ(lines[1].rfind("a14_s01_e01_realworld,s01,walk,0,0,1,standing,", 0), 0u) << lines[1];
  const Json seqs = ReadJson(P("x/sequences.json"));
  EXPECT_EQ(seqs["format"], "hsm.skeleton-sequences");
  EXPECT_EQ(seqs["frames"], 720);
  EXPECT_TRUE(Exists(P("x/effective-config.json")));

  r = Hsm({"train", "skeleton", P("x/features.csv"), "--mapping", KardMapping(), "--protocol",
           "all", "--config", FastConfig(), "--out", P("m"), "--title", "synthetic"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json report = ReadJson(P("m/report.json"));
  EXPECT_EQ(report["format"], "hsm.skeleton-report");
  const Json& lopo = report["protocols"]["lopo"];
  ASSERT_EQ(lopo["folds"].size(), 3u);
  EXPECT_EQ(lopo["folds"][0]["name"], "s01");
  // Three clearly different poses: every unseen person is recognised.
  EXPECT_GE(lopo["systems"]["posture"]["accuracy"]["mean"].get<double>(), 0.95) << lopo.dump();
  EXPECT_GE(lopo["systems"]["joint"]["accuracy"]["mean"].get<double>(), 0.95);
  EXPECT_EQ(lopo["systems"]["joint"]["pooled"]["total"], 720);
  // The majority-class baseline: three balanced classes, so about a third.
  EXPECT_EQ(lopo["systems"]["majority"]["pooled"]["total"], 720);
  EXPECT_LT(lopo["systems"]["majority"]["accuracy"]["mean"].get<double>(), 0.5);
  EXPECT_EQ(report["protocols"]["lfo"]["folds"].size(), 3u);
  for (const char* f : {"model.json", "report.md", "timing.json", "confusion-lopo-posture.png",
                        "confusion-lopo-joint.png", "confusion-lfo-joint.png"})
    EXPECT_TRUE(Exists(P(std::string("m/") + f))) << f;
  EXPECT_EQ(ReadFile(P("m/confusion-lopo-joint.png")).substr(0, 8), kPngSignature);
  const std::string md = ReadFile(P("m/report.md"));
  EXPECT_NE(md.find("Leave one person out"), std::string::npos);
  EXPECT_NE(md.find("| s03 |"), std::string::npos);

  // Same seed: the same model and report, byte for byte.
  r = Hsm({"train", "skeleton", P("x/features.csv"), "--mapping", KardMapping(), "--protocol",
           "all", "--config", FastConfig(), "--out", P("m2"), "--title", "synthetic", "--threads",
           "2", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(ReadFile(P("m/model.json")), ReadFile(P("m2/model.json")));
  Json a = ReadJson(P("m/report.json")), b = ReadJson(P("m2/report.json"));
  a.erase("hsm_version");
  b.erase("hsm_version");
  EXPECT_EQ(a.dump(), b.dump());

  // classify -> observation log -> map-replay.
  r = Hsm({"classify", P("x/features.csv"), "--model", P("m/model.json"), "--place", "desk_0",
           "--mapping", KardMapping(), "--back-to-back", "--start", "3600", "--out", P("c")});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.err.find("720 frames classified"), std::string::npos) << r;
  const auto frames = ReadLines(P("c/frames.jsonl"));
  ASSERT_EQ(frames.size(), 721u);  // header + one record per frame
  const Json first = Json::parse(frames[1]);
  EXPECT_EQ(first["t"], 3600.0);
  EXPECT_EQ(first["place"], "desk_0");
  EXPECT_EQ(first["evidence"][0]["source"], "skeleton");
  EXPECT_EQ(first["evidence"][0]["dist"].size(), 6u);
  EXPECT_EQ(first["truth"], "neutral");
  const auto ev = ReadLines(P("c/evidence.jsonl"));
  // 40 frames at 30 Hz = 1.3 s per sequence: records at 0 s and 1 s of each of 18.
  EXPECT_EQ(ev.size(), 1u + 36u);
  int right = 0;
  for (size_t i = 1; i < ev.size(); ++i) {
    const Json rec = Json::parse(ev[i]);
    const auto d = rec["evidence"][0]["dist"].get<std::vector<double>>();
    const char* names[] = {"concentrating", "tired", "relaxed", "napping", "social", "neutral"};
    right += names[std::max_element(d.begin(), d.end()) - d.begin()] == rec["truth"];
  }
  EXPECT_GE(right, 34);
  WriteFile(P("places.yaml"), "places:\n  - {name: desk_0, pose: [3.0, 11.6, 1.5708]}\n");
  r = Hsm({"map-replay", "--log", P("c/evidence.jsonl"), "--places", P("places.yaml"), "--out",
           P("r"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json maps = ReadJson(P("r/maps.json"));
  EXPECT_EQ(maps["replay"]["records"], 36);
  EXPECT_EQ(maps["replay"]["scored"], 36);
}

TEST_F(Skeleton, ActivitiesAsLabelsAndFixedParameters) {
  WriteKard("kard", 2);
  ASSERT_EQ(Hsm({"extract", "skeleton", P("kard"), "--format", "kard", "--out", P("x"), "--quiet"})
                .exit_code,
            0);
  const RunResult r = Hsm({"train", "skeleton", P("x/features.csv"), "--activities", "--protocol",
                           "lopo", "--c", "10", "--gamma", "0.5", "--models", "joint", "--out",
                           P("m"), "--quiet", "--export-libsvm", P("d.txt")});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json report = ReadJson(P("m/report.json"));
  EXPECT_EQ(report["labels"], Json({"drink", "phone_call", "walk"}));
  EXPECT_FALSE(report["protocols"]["lopo"]["systems"].contains("posture"));
  EXPECT_EQ(report["model"]["joint"]["selection"]["protocol"], "fixed");
  // Every frame of 2 persons x 3 activities x 2 repetitions x 40 (auto stride: 1).
  const auto libsvm = ReadLines(P("d.txt"));
  EXPECT_EQ(libsvm.size(), 12u * 40u);
  EXPECT_EQ(libsvm[0].rfind("0 1:", 0), 0u) << libsvm[0];
}

TEST_F(Skeleton, LopoFoldWithAClassMissingFromTraining) {
  // Only s01 drinks: in the fold that holds s01 out, "relaxed" has no training frame.
  WriteKard("kard", 3, /*drink_persons=*/1);
  ASSERT_EQ(Hsm({"extract", "skeleton", P("kard"), "--format", "kard", "--out", P("x"), "--quiet"})
                .exit_code,
            0);
  const RunResult r = Hsm({"train", "skeleton", P("x/features.csv"), "--mapping", KardMapping(),
                           "--config", FastConfig(), "--out", P("m"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json lopo = ReadJson(P("m/report.json"))["protocols"]["lopo"];
  EXPECT_EQ(lopo["folds"][0]["name"], "s01");
  EXPECT_EQ(lopo["folds"][0]["classes_without_training_frames"], Json({"relaxed"}));
  EXPECT_EQ(lopo["folds"][1]["classes_without_training_frames"], Json::array());
  // Its frames cannot be recognised: recall 0, not a crash or a made-up value.
  const Json& relaxed = lopo["systems"]["joint"]["pooled"]["per_class"][2];
  EXPECT_EQ(relaxed["support"], 80);
  EXPECT_EQ(relaxed["recall"], 0.0);
  EXPECT_NE(ReadFile(P("m/report.md")).find("lack a class"), std::string::npos);
}

TEST_F(Skeleton, Cad60ExampleWithLabels) {
  const std::string example = DataDir() + "/skeletons/cad60-format-example.txt";
  if (!Exists(example)) GTEST_SKIP() << "real data absent: " << example << " (set HSM_DATA)";
  std::filesystem::create_directories(P("cad"));
  std::filesystem::copy_file(example, P("cad/0512164529.txt"));
  WriteFile(P("labels.csv"), "file,person,activity\n0512164529.txt,person1,still\n");
  RunResult r = Hsm({"extract", "skeleton", P("cad"), "--format", "cad60", "--labels",
                     P("labels.csv"), "--out", P("x")});
  ASSERT_EQ(r.exit_code, 0) << r;
  const auto lines = ReadLines(P("x/features.csv"));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1].rfind("0512164529,person1,still,1,0,1,standing,", 0), 0u) << lines[1];
  // Frame 3's right hand has confidence 0: kept, marked invalid.
  EXPECT_EQ(lines[3].rfind("0512164529,person1,still,3,0.06666666666666666", 0), 0u) << lines[3];
  EXPECT_NE(lines[3].find(",0,standing,"), std::string::npos) << lines[3];
  EXPECT_EQ(ReadJson(P("x/sequences.json"))["invalid_frames"], 1);
  // Without the labels CSV: a usage/config error that says what is missing.
  r = Hsm({"extract", "skeleton", P("cad"), "--format", "cad60", "--out", P("y")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("labels"), std::string::npos) << r;
}

TEST_F(Skeleton, Cad60AsDistributedFoldersWithActivityLabels) {
  const std::string example = DataDir() + "/skeletons/cad60-format-example.txt";
  if (!Exists(example)) GTEST_SKIP() << "real data absent: " << example << " (set HSM_DATA)";
  // CAD-60's own layout: data1 ... data4 of <id>.txt with an activityLabel.txt each.
  for (const std::string d : {"data1", "data2"}) std::filesystem::create_directories(P("cad/" + d));
  std::filesystem::copy_file(example, P("cad/data1/0512164529.txt"));
  std::filesystem::copy_file(example, P("cad/data2/0510160858.txt"));
  WriteFile(P("cad/data1/activityLabel.txt"), "0512164529,talking on the phone,\n");
  WriteFile(P("cad/data2/activityLabel.txt"), "0510160858,working on computer,\n");
  RunResult r = Hsm({"extract", "skeleton", P("cad"), "--format", "cad60", "--out", P("x")});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json seqs = ReadJson(P("x/sequences.json"))["sequences"];
  ASSERT_EQ(seqs.size(), 2u);
  EXPECT_EQ(seqs[0]["person"], "person1");
  EXPECT_EQ(seqs[0]["activity"], "talking_on_the_phone");
  EXPECT_EQ(seqs[1]["person"], "person2");
  EXPECT_EQ(seqs[1]["activity"], "working_on_computer");
  // A data folder without its activityLabel.txt: a data error naming the folder.
  std::filesystem::create_directories(P("cad/data3"));
  std::filesystem::copy_file(example, P("cad/data3/0511121410.txt"));
  r = Hsm({"extract", "skeleton", P("cad"), "--format", "cad60", "--out", P("y")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find(P("cad/data3") + ": a CAD-60 data folder without its activityLabel.txt"),
            std::string::npos)
      << r;
  // An activityLabel.txt naming a recording that is not there.
  WriteFile(P("cad/data3/activityLabel.txt"), "0511121410,still,\n0511999999,random,\n");
  r = Hsm({"extract", "skeleton", P("cad"), "--format", "cad60", "--out", P("y")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find(P("cad/data3/activityLabel.txt") + ":2"), std::string::npos) << r;
  EXPECT_NE(r.err.find("0511999999.txt does not exist"), std::string::npos) << r;
  // An empty folder.
  std::filesystem::create_directories(P("none"));
  r = Hsm({"extract", "skeleton", P("none"), "--format", "cad60", "--out", P("z")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find(P("none") + ": no cad60 data files"), std::string::npos) << r;
}

TEST_F(Skeleton, LeaveOneDataSetOut) {
  // Two "data sets" of the same activities (walk, phone call, drink), one shifted sideways.
  WriteKard("kard_a", 2);
  WriteKard("kard_b", 3);
  for (const std::string s : {"kard_a", "kard_b"}) {
    const RunResult r =
        Hsm({"extract", "skeleton", P(s), "--format", "kard", "--out", P("feat/" + s), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r;
  }
  const std::string mapping = SourceDir() + "/datasets/kard/office-contexts.yaml";
  RunResult r = Hsm({"train", "skeleton", "a=" + P("feat/kard_a/features.csv"),
                     P("feat/kard_b/features.csv"), "--mapping", mapping, "--protocol", "lodo",
                     "--c", "1", "--gamma", "0.1", "--out", P("m"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json rep = ReadJson(P("m/report.json"));
  const Json& lodo = rep["protocols"]["lodo"];
  ASSERT_EQ(lodo["folds"].size(), 2u);
  EXPECT_EQ(lodo["folds"][0]["name"], "a");       // named by the NAME= prefix
  EXPECT_EQ(lodo["folds"][1]["name"], "kard_b");  // and by the table's folder
  EXPECT_EQ(
      lodo["folds"][0]["test_frames"].get<long>() + lodo["folds"][1]["test_frames"].get<long>(),
      rep["counts"]["labelled"].get<long>());
  EXPECT_TRUE(rep["counts"]["per_set"].contains("a"));
  // Persons of different sets stay apart: 2 + 3.
  EXPECT_EQ(lodo["systems"]["joint"]["per_person_accuracy"].size(), 5u);
  EXPECT_TRUE(lodo["systems"]["joint"]["per_person_accuracy"].contains("kard_b/s03"));
  EXPECT_NE(ReadFile(P("m/report.md")).find("### Per held-out data set"), std::string::npos);
  EXPECT_TRUE(Exists(P("m/model.json")));
  // Each feature's distribution per set: kard_b is shifted sideways, so some feature's sets
  // differ; a picture per feature, linked from the report.
  const Json& shift = rep["feature_shift"];
  ASSERT_EQ(shift.size(), 9u);  // the thesis features
  EXPECT_GT(shift[0]["ks"].get<double>(), 0.0);
  EXPECT_GE(shift[0]["ks"].get<double>(), shift[8]["ks"].get<double>());  // most shifted first
  EXPECT_EQ(shift[0]["pair"], "a / kard_b");
  EXPECT_TRUE(shift[0]["sets"].contains("kard_b"));
  for (const auto& x : shift)
    EXPECT_TRUE(Exists(P("m/feature-shift/" + x["feature"].get<std::string>() + ".png"))) << x;
  EXPECT_NE(ReadFile(P("m/report.md")).find("## Features by data set"), std::string::npos);
  // lodo with one table, a mapping count that fits neither, --activities with several tables.
  r = Hsm({"train", "skeleton", P("feat/kard_a/features.csv"), "--mapping", mapping, "--protocol",
           "lodo", "--out", P("m2")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("at least two"), std::string::npos) << r;
  r = Hsm({"train", "skeleton", P("feat/kard_a/features.csv"), P("feat/kard_b/features.csv"),
           P("feat/kard_b/features.csv"), "--mapping", mapping, "--mapping", mapping, "--out",
           P("m3")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("3 tables, 2 mappings"), std::string::npos) << r;
  r = Hsm({"train", "skeleton", P("feat/kard_a/features.csv"), P("feat/kard_b/features.csv"),
           "--activities", "--out", P("m4")});
  EXPECT_EQ(r.exit_code, 2) << r;
  // The same table twice under one name.
  r = Hsm({"train", "skeleton", "x=" + P("feat/kard_a/features.csv"),
           "x=" + P("feat/kard_b/features.csv"), "--mapping", mapping, "--out", P("m5")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("'x' is empty or given twice"), std::string::npos) << r;
  // A missing table.
  r = Hsm({"train", "skeleton", "y=" + P("nope.csv"), P("feat/kard_b/features.csv"), "--mapping",
           mapping, "--out", P("m6")});
  EXPECT_EQ(r.exit_code, 2) << r;
}

TEST_F(Skeleton, BadInputs) {
  std::filesystem::create_directories(P("k"));
  // Empty file.
  WriteFile(P("k/a14_s01_e01_realworld.txt"), "");
  RunResult r = Hsm({"extract", "skeleton", P("k"), "--format", "kard", "--out", P("x")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("a14_s01_e01_realworld.txt"), std::string::npos) << r;
  EXPECT_NE(r.err.find("no frames"), std::string::npos) << r;
  // A missing joint: 29 lines = one frame and an incomplete one.
  std::string two = KardFrame({-200, -150, 2480}, 0, 0) + KardFrame({-200, -150, 2480}, 0, 1);
  two.erase(two.rfind('\n', two.size() - 2) + 1);
  WriteFile(P("k/a14_s01_e01_realworld.txt"), two);
  r = Hsm({"extract", "skeleton", P("k"), "--format", "kard", "--out", P("x")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("a14_s01_e01_realworld.txt"), std::string::npos) << r;
  EXPECT_NE(r.err.find("frame 1"), std::string::npos) << r;
  // NaN coordinates: the frame is dropped and counted, the rest extracted.
  std::string nan = KardFrame({-200, -150, 2480}, 0, 0);
  nan.replace(0, nan.find(' '), "nan");
  WriteFile(P("k/a14_s01_e01_realworld.txt"),
            KardFrame({-200, -150, 2480}, 0, 0) + nan + KardFrame({-200, -150, 2480}, 0, 2));
  r = Hsm({"extract", "skeleton", P("k"), "--format", "kard", "--out", P("x")});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r;
  EXPECT_EQ(ReadJson(P("x/sequences.json"))["frames_dropped"], 1);
  EXPECT_EQ(ReadLines(P("x/features.csv")).size(), 3u);
  // Infinite coordinates in every frame: nothing left.
  WriteFile(P("k/a14_s01_e01_realworld.txt"), std::string(nan).replace(0, 3, "inf"));
  r = Hsm({"extract", "skeleton", P("k"), "--format", "kard", "--out", P("x2")});
  EXPECT_EQ(r.exit_code, 1) << r;
  // A labels CSV naming a file that is not there.
  WriteFile(P("k/a14_s01_e01_realworld.txt"), KardFrame({-200, -150, 2480}, 0, 0));
  WriteFile(P("labels.csv"), "file,person,activity\nnot_there.txt,p1,walk\n");
  r = Hsm({"extract", "skeleton", P("k"), "--format", "cad60", "--labels", P("labels.csv"), "--out",
           P("x3")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("labels.csv:2"), std::string::npos) << r;
  EXPECT_NE(r.err.find("not_there.txt"), std::string::npos) << r;
  // An unknown format.
  r = Hsm({"extract", "skeleton", P("k"), "--format", "bvh", "--out", P("x4")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("bvh"), std::string::npos) << r;
}

TEST_F(Skeleton, BadTrainingInputs) {
  WriteKard("kard", 2);
  ASSERT_EQ(Hsm({"extract", "skeleton", P("kard"), "--format", "kard", "--out", P("x"), "--quiet"})
                .exit_code,
            0);
  // Neither --mapping nor --activities.
  RunResult r = Hsm({"train", "skeleton", P("x/features.csv"), "--out", P("m")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("--activities"), std::string::npos) << r;
  // A mapping naming an unknown context.
  WriteFile(P("map.yaml"),
            "format: hsm.label-mapping\nversion: 1\nlabels: [concentrating, tired, relaxed, "
            "napping, social, neutral]\nmap:\n  walk: strolling\n  phone_call: social\n  drink: "
            "relaxed\n");
  r = Hsm({"train", "skeleton", P("x/features.csv"), "--mapping", P("map.yaml"), "--out", P("m")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("map.yaml"), std::string::npos) << r;
  EXPECT_NE(r.err.find("strolling"), std::string::npos) << r;
  // A mapping that forgets an activity of the data.
  WriteFile(P("map2.yaml"),
            "format: hsm.label-mapping\nversion: 1\nlabels: [social, neutral]\nmap:\n  walk: "
            "neutral\n  phone_call: social\n");
  r = Hsm({"train", "skeleton", P("x/features.csv"), "--mapping", P("map2.yaml"), "--out", P("m")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("'drink' is not mapped"), std::string::npos) << r;
  // One person only: no leave-one-person-out.
  WriteKard("one", 1);
  ASSERT_EQ(Hsm({"extract", "skeleton", P("one"), "--format", "kard", "--out", P("y"), "--quiet"})
                .exit_code,
            0);
  r = Hsm({"train", "skeleton", P("y/features.csv"), "--mapping", KardMapping(), "--out", P("m")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("at least 2 persons"), std::string::npos) << r;
  // A feature table that is not one.
  WriteFile(P("bad.csv"), "a,b,c\n1,2,3\n");
  r = Hsm({"train", "skeleton", P("bad.csv"), "--activities", "--out", P("m")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("bad.csv:1"), std::string::npos) << r;
  // classify: a mapping whose labels differ from the model's.
  r = Hsm({"train", "skeleton", P("x/features.csv"), "--activities", "--protocol", "none", "--c",
           "1", "--gamma", "1", "--out", P("act"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  r = Hsm({"classify", P("x/features.csv"), "--model", P("act/model.json"), "--place", "desk",
           "--mapping", KardMapping(), "--out", P("c")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("labels differ"), std::string::npos) << r;
}

TEST_F(Skeleton, RealFlorenceLopo) {
  const std::string data = DataDir() + "/skeletons/florence";
  if (!Exists(data)) GTEST_SKIP() << "real data absent: " << data << " (set HSM_DATA)";
  RunResult r =
      Hsm({"extract", "skeleton", data, "--format", "florence", "--out", P("x"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(ReadLines(P("x/features.csv")).size(), 3803u);
  r = Hsm({"train", "skeleton", P("x/features.csv"), "--mapping",
           SourceDir() + "/datasets/florence/office-contexts.yaml", "--threads", "2", "--out",
           P("m"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json lopo = ReadJson(P("m/report.json"))["protocols"]["lopo"];
  ASSERT_EQ(lopo["folds"].size(), 10u);
  // Three contexts (social, relaxed, concentrating); chance is below 0.5. Measured 0.78-0.80.
  EXPECT_GE(lopo["systems"]["joint"]["accuracy"]["mean"].get<double>(), 0.7);
  EXPECT_GE(lopo["systems"]["posture"]["accuracy"]["mean"].get<double>(), 0.7);
}

TEST_F(Skeleton, RealPostureRulesLeavingOneSetOut) {
  const std::string flo = DataDir() + "/skeletons/florence",
                    utk = DataDir() + "/skeletons/utkinect";
  if (!Exists(flo) || !Exists(utk)) GTEST_SKIP() << "real data absent under " << DataDir();
  for (const auto& [dir, format] : {std::pair{flo, "florence"}, std::pair{utk, "utkinect"}}) {
    const RunResult r = Hsm({"extract", "skeleton", dir, "--format", format, "--out",
                             P(std::string("x-") + format), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r;
  }
  const std::string flo_truth = SourceDir() + "/datasets/florence/posture.yaml";
  const std::string utk_truth = SourceDir() + "/datasets/utkinect/posture.yaml";
  RunResult r = Hsm({"eval", "posture", "florence=" + P("x-florence/features.csv"),
                     "utkinect=" + P("x-utkinect/features.csv"), "--truth", flo_truth, "--truth",
                     utk_truth, "--out", P("post"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json j = ReadJson(P("post/posture-report.json"));
  ASSERT_EQ(j["data_sets"].size(), 2u);
  const Json& utkinect = j["data_sets"][1];
  EXPECT_EQ(utkinect["name"], "utkinect");
  // UTKinect's tall people sit with their heads near 1.3 m: the thesis' 1,350 mm misses a
  // quarter of them (measured 0.774), the thighs do not (0.932).
  const double head = utkinect["head_height"]["at_default"]["sitting_recall"].get<double>();
  const double legs = utkinect["legs"]["at_default"]["sitting_recall"].get<double>();
  EXPECT_LT(head, 0.85);
  EXPECT_GT(legs, 0.9);
  EXPECT_GT(utkinect["legs"]["at_default"]["standing_recall"].get<double>(), 0.99);
  EXPECT_GT(utkinect["legs"]["at_default"]["sitting_frames"].get<long>(), 100);
  // The threshold chosen on Florence alone, scored on UTKinect.
  EXPECT_TRUE(utkinect["legs"].contains("held_out_chosen"));
  const std::string md = ReadFile(P("post/posture-report.md"));
  EXPECT_NE(md.find("## Leave one data set out"), std::string::npos);
  EXPECT_NE(md.find("| utkinect |"), std::string::npos);

  // Bad input: a truth file that misses an activity, truth files not matching the tables, a
  // table that is not one.
  WriteFile(P("short.yaml"),
            "format: hsm.label-mapping\nversion: 1\n"
            "labels: [standing, sitting, sitting_down, standing_up]\nmap: {wave: standing}\n");
  r = Hsm({"eval", "posture", P("x-florence/features.csv"), "--truth", P("short.yaml"), "--out",
           P("bad1")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("short.yaml"), std::string::npos) << r;
  EXPECT_NE(r.err.find("not mapped"), std::string::npos) << r;
  r = Hsm({"eval", "posture", "a=" + P("x-florence/features.csv"),
           "b=" + P("x-utkinect/features.csv"), "c=" + P("x-utkinect/features.csv"), "--truth",
           flo_truth, "--truth", utk_truth, "--out", P("bad2")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("one --truth for every feature table"), std::string::npos) << r;
  r = Hsm({"eval", "posture", flo_truth, "--truth", flo_truth, "--out", P("bad3")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("not an hsm skeleton feature table"), std::string::npos) << r;
}

}  // namespace
}  // namespace hsm::e2e
