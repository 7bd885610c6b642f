// The RGB-D pipeline end to end on real skeleton motion (KARD): hsm render -> hsm train hog
// (HOG beside the skeleton classifier, LOPO and LFO) -> hsm extract rgbd (detections scored
// against the masks, features, evidence that the observation-log reader takes); and the bad
// input of hsm extract rgbd: 8-bit depth, size mismatch, unparsable lists, no valid depth,
// zero focal length.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "e2e/e2e_util.h"
#include "hsm/core/labels.h"
#include "hsm/io/image.h"
#include "hsm/io/observation_log.h"
#include "hsm/io/rgbd_sequence.h"

namespace hsm::e2e {
namespace {

const std::string kKard = DataDir() + "/skeletons/kard";
const std::string kMapping = SourceDir() + "/datasets/kard/office-contexts.yaml";

// draw_x (concentrating) and drink (relaxed) by two people: two contexts, two folds of LOPO.
RunResult RenderKard(const TempDir& tmp, const std::string& out,
                     const std::string& sequences =
                         "a06_s01_e01_realworld,a06_s02_e01_realworld,a16_s01_e01_realworld,"
                         "a16_s02_e01_realworld") {
  const std::string cam = tmp.path() + "/cam.yaml";
  WriteFile(cam, "camera:\n  height_m: 1.3\n");
  return RunHsm(
      {"render", "--skeletons",  kKard, "--format", "kard", "--sequence", sequences, "--views",
       "4",      "--max-frames", "3",   "--stride", "8",    "--people",   "2",       "--config",
       cam,      "--out",        out,   "--quiet"},
      tmp.path());
}

TEST(RgbdPipeline, RenderTrainHogAndExtractEvidence) {
  if (!Exists(kKard)) GTEST_SKIP() << kKard << " is not there";
  TempDir tmp;
  const std::string render = tmp.path() + "/render";
  RunResult r = RenderKard(tmp, render);
  ASSERT_EQ(r.exit_code, 0) << r;
  ASSERT_EQ(ReadJson(render + "/render.json")["sequences"].size(), 4u);

  const std::string hog = tmp.path() + "/hog";
  r = RunHsm({"train", "hog", render, "--mapping", kMapping, "--out", hog, "--threads", "2"},
             tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json report = ReadJson(hog + "/report.json");
  EXPECT_EQ(report["format"], "hsm.hog-report");
  // 4 sequences x 4 views x 3 frames, every one detected.
  EXPECT_EQ(report["counts"]["samples"].get<int>(), 48) << report["counts"];
  EXPECT_EQ(report["counts"]["per_class"]["concentrating"].get<int>(), 24);
  for (const char* p : {"lopo", "lfo"}) {
    const Json& systems = report["protocols"][p]["systems"];
    for (const char* s : {"hog", "hog-flat", "posture", "joint", "majority"}) {
      ASSERT_TRUE(systems.contains(s)) << p << " " << s;
      const double acc = systems[s]["accuracy"]["mean"].get<double>();
      EXPECT_GE(acc, 0.0);
      EXPECT_LE(acc, 1.0);
      EXPECT_EQ(systems[s]["pooled"]["total"].get<int>(), std::string(p) == "lopo" ? 48 : 10 * 10)
          << p << " " << s;
    }
  }
  // LOPO: two folds, one per person; LFO: 10 repeats.
  EXPECT_EQ(report["protocols"]["lopo"]["folds"].size(), 2u);
  EXPECT_EQ(report["protocols"]["lfo"]["folds"].size(), 10u);
  // Draw-a-cross and drink differ in the arms: the user-dependent HOG classifier tells them apart
  // (chance 0.5; measured 0.80 with the thesis' detector, 0.78 with the defaults, whose masks
  // leave out horizontal surfaces: 10 test frames per repeat, so one frame is 0.1).
  EXPECT_GE(report["protocols"]["lfo"]["systems"]["hog"]["accuracy"]["mean"].get<double>(), 0.75);
  const std::string md = ReadFile(hog + "/report.md");
  EXPECT_NE(md.find("| hog |"), std::string::npos);
  EXPECT_NE(md.find("| posture |"), std::string::npos);
  EXPECT_TRUE(Exists(hog + "/confusion-lopo-hog.png"));
  const Json model = ReadJson(hog + "/model.json");
  EXPECT_EQ(model["format"], "hsm.hog-model");
  EXPECT_EQ(model["svm"]["subclasses"].size(), 8u);  // 4 views = 4 segments x 2 contexts

  // Extract: detections scored against the masks, features, evidence.
  const std::string x = tmp.path() + "/x";
  r = RunHsm({"extract", "rgbd", render, "--model", hog + "/model.json", "--mapping", kMapping,
              "--place", "desk", "--out", x, "--quiet"},
             tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json summary = ReadJson(x + "/summary.json");
  EXPECT_EQ(summary["frames"].get<int>(), 48);
  EXPECT_GE(summary["score"]["precision"].get<double>(), 0.95) << summary["score"];
  EXPECT_GE(summary["score"]["recall_in_range"].get<double>(), 0.95) << summary["score"];
  EXPECT_GT(summary["evidence"]["scored"].get<int>(), 40);
  // Each detection carries its body's shape: a person's width across the line of sight and reach.
  const Json first = Json::parse(ReadLines(x + "/detections.jsonl").at(0));
  bool shaped = false;
  for (const Json& p : first["people"])
    shaped |= p["width_m"].get<double>() > 0.2 && p["width_m"].get<double>() < 1.2 &&
              p["reach_m"].get<double>() > 0.1 && p["reach_m"].get<double>() < 1.0;
  EXPECT_TRUE(shaped) << first.dump();
  const std::vector<std::string> csv = ReadLines(x + "/features.csv");
  ASSERT_GE(csv.size(), 49u);
  EXPECT_TRUE(StartsWith(csv[0], "sequence,t,track,truth,head_height_m,speed_m_s,hog_0,"));
  const LabelSet labels(model["labels"].get<std::vector<std::string>>());
  for (const char* log : {"/frames.jsonl", "/evidence.jsonl"}) {
    io::ObservationLogReader reader(x + log, labels);
    io::Observation o;
    int n = 0, with_truth = 0;
    while (reader.Next(&o)) {
      ++n;
      EXPECT_EQ(o.place.value_or(""), "desk");
      ASSERT_EQ(o.evidence.size(), 1u);
      EXPECT_EQ(o.evidence[0].source, "hog");
      with_truth += o.truth.has_value();
    }
    EXPECT_GT(n, 0) << log;
    EXPECT_GT(with_truth, 0) << log;
  }
  // --back-to-back lays the 16 views (each about 1 s of frames from t = 0) end to end.
  r = RunHsm({"extract", "rgbd", render, "--model", hog + "/model.json", "--back-to-back", "--out",
              tmp.path() + "/b2b", "--quiet"},
             tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  io::ObservationLogReader reader(tmp.path() + "/b2b/evidence.jsonl", labels);
  io::Observation o;
  double last = 0;
  while (reader.Next(&o)) last = o.t;
  EXPECT_GT(last, 15.0);
}

// A two-frame TUM sequence written by hand: frame 0 good, frame 1 as `bad` makes it.
std::string WriteSequence(const TempDir& tmp, const std::string& name,
                          const std::string& bad = "") {
  const std::string dir = tmp.path() + "/" + name;
  cv::Mat depth(480, 640, CV_16UC1, cv::Scalar(7500));  // a wall at 1.5 m
  cv::Mat rgb(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  std::filesystem::create_directories(dir + "/rgb");
  std::filesystem::create_directories(dir + "/depth");
  std::string rgb_txt = "# rgb\n", depth_txt = "# depth\n";
  for (int i = 0; i < 2; ++i) {
    const std::string t = std::to_string(i) + ".000000";
    cv::Mat d = depth, c = rgb;
    if (i == 1 && bad == "8bit") d.convertTo(d, CV_8UC1, 1.0 / 64);
    if (i == 1 && bad == "size") cv::resize(c, c, cv::Size(320, 240));
    if (i == 1 && bad == "nodepth") d.setTo(0);
    hsm::io::WritePng(dir + "/depth/" + t + ".png", d);
    hsm::io::WritePng(dir + "/rgb/" + t + ".png", c);
    rgb_txt += t + " rgb/" + t + ".png\n";
    depth_txt += t + " depth/" + t + ".png\n";
  }
  if (bad == "line") rgb_txt += "not-a-time rgb/x.png\n";
  WriteFile(dir + "/rgb.txt", rgb_txt);
  WriteFile(dir + "/depth.txt", depth_txt);
  return dir;
}

TEST(RgbdPipeline, BadFramesAreNamedOrSkippedAndCounted) {
  TempDir tmp;
  struct Case {
    std::string bad, message;
  };
  for (const Case& c : std::vector<Case>{{"8bit", "16-bit"},
                                         {"size", "320x240"},
                                         {"nodepth", "no valid depth"},
                                         {"line", "rgb.txt:4"}}) {
    const std::string dir = WriteSequence(tmp, "seq_" + c.bad, c.bad);
    RunResult r = RunHsm({"extract", "rgbd", dir, "--out", tmp.path() + "/o_" + c.bad, "--quiet"},
                         tmp.path());
    EXPECT_NE(r.exit_code, 0) << c.bad << r;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.bad << r;
    if (c.bad == "line") continue;  // a broken list is not a frame to skip
    EXPECT_NE(r.err.find("1.000000"), std::string::npos) << c.bad << r;  // the frame's name
    const std::string out = tmp.path() + "/s_" + c.bad;
    r = RunHsm({"extract", "rgbd", dir, "--skip-bad", "--out", out, "--quiet"}, tmp.path());
    ASSERT_EQ(r.exit_code, 0) << c.bad << r;
    const Json s = ReadJson(out + "/summary.json");
    EXPECT_EQ(s["frames"].get<int>(), 1) << c.bad;
    EXPECT_EQ(s["skipped"].get<int>(), 1) << c.bad;
  }
  // A camera with zero focal length, from the sequence's camera.yaml or --config.
  const std::string dir = WriteSequence(tmp, "seq_cam");
  WriteFile(dir + "/camera.yaml", "camera:\n  fx: 0\n");
  RunResult r = RunHsm({"extract", "rgbd", dir, "--out", tmp.path() + "/o_cam"}, tmp.path());
  EXPECT_NE(r.exit_code, 0) << r;
  EXPECT_NE(r.err.find("camera.fx"), std::string::npos) << r;
  WriteFile(dir + "/camera.yaml", "camera:\n  fx: 525\n");
  const std::string cfg = tmp.path() + "/bad.yaml";
  WriteFile(cfg, "camera:\n  fy: 0\n");
  r = RunHsm({"extract", "rgbd", dir, "--config", cfg, "--out", tmp.path() + "/o_cfg"}, tmp.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("camera.fy"), std::string::npos) << r;
  // The good sequence: one wall, no person, every frame read.
  r = RunHsm({"extract", "rgbd", dir, "--out", tmp.path() + "/o_ok", "--quiet"}, tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(ReadJson(tmp.path() + "/o_ok/summary.json")["frames"].get<int>(), 2);
  // Not a sequence, and --mapping without --model.
  r = RunHsm({"extract", "rgbd", tmp.path() + "/nothing", "--out", tmp.path() + "/o_n"},
             tmp.path());
  EXPECT_NE(r.exit_code, 0) << r;
  r = RunHsm({"extract", "rgbd", dir, "--mapping", kMapping, "--out", tmp.path() + "/o_m"},
             tmp.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("--model"), std::string::npos) << r;
}

TEST(RgbdPipeline, HogLeavingOneDataSetOut) {
  if (!Exists(kKard)) GTEST_SKIP() << kKard << " is not there";
  TempDir tmp;
  const std::string a = tmp.path() + "/render-a", b = tmp.path() + "/render-b";
  ASSERT_EQ(RenderKard(tmp, a).exit_code, 0);
  ASSERT_EQ(RenderKard(tmp, b,
                       "a06_s03_e01_realworld,a06_s04_e01_realworld,a16_s03_e01_realworld,"
                       "a16_s04_e01_realworld")
                .exit_code,
            0);
  const std::string out = tmp.path() + "/hog";
  RunResult r = RunHsm({"train", "hog", "first=" + a, b, "--mapping", kMapping, "--protocol",
                        "lodo", "--threads", "2", "--out", out, "--quiet"},
                       tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json report = ReadJson(out + "/report.json");
  const Json& lodo = report["protocols"]["lodo"];
  ASSERT_EQ(lodo["folds"].size(), 2u);
  for (const char* s : {"hog", "hog-flat", "posture", "joint"}) {
    ASSERT_TRUE(lodo["systems"].contains(s)) << s;
    // Every frame of both sets is scored once, by the model of the other set.
    EXPECT_EQ(lodo["systems"][s]["pooled"]["total"].get<int>(), 96) << s;
  }
  EXPECT_EQ(report["counts"]["samples"].get<int>(), 96);
  const std::string md = ReadFile(out + "/report.md");
  EXPECT_NE(md.find("| first |"), std::string::npos) << md;
  EXPECT_NE(md.find("| render-b |"), std::string::npos) << md;
  // Bad input: lodo needs several folders; mappings must match the folders; not a render.
  r = RunHsm({"train", "hog", a, "--mapping", kMapping, "--protocol", "lodo", "--out",
              tmp.path() + "/bad1"},
             tmp.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  r = RunHsm({"train", "hog", a, b, "--mapping", kMapping, "--mapping", kMapping, "--mapping",
              kMapping, "--out", tmp.path() + "/bad2"},
             tmp.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("one --mapping for every render folder"), std::string::npos) << r;
  r = RunHsm({"train", "hog", a, tmp.path(), "--mapping", kMapping, "--out", tmp.path() + "/bad3"},
             tmp.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("no render.json"), std::string::npos) << r;
}

}  // namespace
}  // namespace hsm::e2e
