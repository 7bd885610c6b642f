// Micro-benchmarks of depth human detection and HOG on 640 x 480 RGB-D frames, one core.
// Target: detection + HOG >= 300 frames/s, and within 2x the time needed to decode the frame's
// PNGs.
//  * BM_DecodePngs: what loading a frame costs, from memory: hsm::io::DecodePngBytes (libpng) of
//  the 16-bit depth PNG
//    (5000 units per metre, as io::EncodeDepth writes) and of the 8-bit BGR colour PNG (as
//    `hsm render` writes rgb/), the valid-pixel count and the depth's conversion to metres, as
//    io::LoadRgbdFrame does;
//  * BM_Detect/decimate:N: perception::HumanDetector::Detect alone (buffers reused from frame to
//    frame), with detection.decimate N: 2 is the default, 1 the thesis' full-resolution scan (the
//    baseline: the bodies of the detector before decimation was added, pixel for pixel; it shares
//    the other speed-ups, per-slice seed lists, float maths and reused buffers);
//  * BM_DetectAndHog/decimate:N: detection and the HOG vector of every detection
//    (perception::HogExtractor, default options: depth and intensity, 64 x 128 window, 16 px
//    cells).
// Frames: 8 frames of the project's renderer (sim::RenderFrame, Kinect-like noise and dropouts):
// an office with a chair and a table near the camera, 1.3 m up, looking level; two people
// standing 1.2-1.6 m away (arms down, an arm held out, one behind the other), one person alone
// and the furniture alone: 13 people.
//  * BM_DetectAndHogRange/thesis:N: detection + HOG on 6 frames at office ranges (people 1-5 m
//    away, one behind a desk, walls and a cupboard in range): the defaults (0) and the thesis'
//    detector (1), which sees only the people within 2 m.
// OpenCV runs single-threaded (cv::setNumThreads(0)). Each benchmark reports frames_per_s and
// s_per_frame (CPU time, and items_per_second = frames); the end of the run prints a summary
// against both targets.
// Run: build/rgbd_bench [--benchmark_min_time=0.5] [--benchmark_filter=Detect]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <opencv2/core/utility.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hsm/io/image.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/perception/depth_human_detection.h"
#include "hsm/perception/hog_features.h"
#include "hsm/sim/rgbd_render.h"
#include "summary_main.h"

namespace {

using hsm::geometry::Joint;
using hsm::perception::HumanDetection;
using hsm::perception::HumanDetectionOptions;
using hsm::perception::HumanDetector;

constexpr double kTargetFramesPerS = 300;
constexpr double kTargetDecodeRatio = 2;
const int kDefaultDecimate = HumanDetectionOptions{}.decimate;

// A person standing at (x, y) in world metres, `height` tall (head joint), arms down; with
// `reach` the left hand held out `reach` metres forward (along -x, towards the camera) at
// shoulder height.
hsm::sim::JointsWorld Standing(double x, double y, double height = 1.65, double reach = 0) {
  return hsm::sim::StandingPose(x, y, height, reach);
}

struct Frame {
  std::string depth_png, bgr_png;
  cv::Mat depth_m, bgr;  // as decoded
};

struct Data {
  hsm::io::CameraConfig cam;
  std::vector<Frame> frames;
  std::optional<hsm::perception::HogExtractor> hog;
  std::string label;
};

// Rendered and encoded once.
const Data& GetData() {
  static const Data data = [] {
    Data d;
    d.cam.height_m = 1.3;
    hsm::sim::OfficeScene office = hsm::sim::DefaultOfficeScene();
    office.boxes.push_back({"chair_near", {0.1, 1.0, 0}, {0.6, 1.5, 0.46}, 0.35});
    office.boxes.push_back({"table_near", {-0.6, -1.6, 0}, {0.4, -1.0, 0.74}, 0.5});
    // Camera at (1.6, 0), 1.3 m up, looking along -x.
    const Eigen::Isometry3d pose = hsm::sim::LookAt({1.6, 0, 1.3}, {0, 0, 1.3});
    const std::vector<std::vector<hsm::sim::JointsWorld>> scenes = {
        {Standing(0.2, 0.45), Standing(0.4, -0.55, 1.55)},
        {Standing(0.1, 0.6, 1.75), Standing(0.3, -0.3, 1.6)},
        {Standing(0.2, -0.5), Standing(0.3, 0.7, 1.55)},
        {Standing(0.25, 0.35, 1.7, 0.5), Standing(0.35, -0.6, 1.6)},
        {Standing(0.0, 0.5, 1.8), Standing(0.4, 0.0, 1.5, 0.45)},
        {Standing(0.3, -0.1, 1.6), Standing(-0.1, 0.25, 1.75)},  // one behind the other
        {Standing(0.2, 0.1, 1.7)},
        {},
    };
    uint64_t k = 0;
    for (const auto& people : scenes) {
      const hsm::sim::RenderedFrame r = hsm::sim::RenderFrame(
          d.cam, pose, people, hsm::sim::BodyShape{}, office, hsm::sim::DepthSensor{}, 7, k++);
      Frame f;
      const cv::Mat& bgr = r.bgr;  // the colour image, as `hsm render` writes rgb/
      f.depth_png =
          hsm::io::EncodePngBytes(hsm::io::EncodeDepth(r.depth_m, d.cam.depth_scale), "depth");
      f.bgr_png = hsm::io::EncodePngBytes(bgr, "bgr");
      f.bgr = hsm::io::DecodePngBytes(f.bgr_png, "bgr");
      hsm::io::DecodePngBytes(f.depth_png, "depth")
          .convertTo(f.depth_m, CV_32F, 1.0 / d.cam.depth_scale);
      d.frames.push_back(std::move(f));
    }
    d.hog.emplace();
    size_t people = 0, bytes = 0;
    HumanDetector detector;
    for (const Frame& f : d.frames) {
      people += detector.Detect(f.depth_m, f.bgr, d.cam).size();
      bytes += f.depth_png.size() + f.bgr_png.size();
    }
    d.label = std::to_string(d.frames.size()) + " frames 640x480, " + std::to_string(people) +
              " detections, " + std::to_string(bytes / 1024 / d.frames.size()) + " KiB PNG/frame";
    return d;
  }();
  return data;
}

// Office ranges: a camera 1.3 m up at (6, 0) looking along -x; people 1-5 m away, alone,
// several at once and behind a desk, with side walls, a cupboard and a partition in range.
const Data& GetRangeData() {
  static const Data data = [] {
    Data d;
    d.cam.height_m = 1.3;
    auto at = [](double range, double side, double height = 1.65) {
      return Standing(6.0 - range, side, height);
    };
    hsm::sim::OfficeScene room;
    room.boxes = {{"wall_left", {0, 2.2, 0}, {6, 2.3, 2.6}, 0.8},
                  {"wall_right", {0, -2.3, 0}, {6, -2.2, 2.6}, 0.8},
                  {"cupboard", {2.4, 1.5, 0}, {3.0, 2.2, 1.9}, 0.5},
                  {"partition", {1.7, -2.2, 0}, {1.8, -1.2, 1.5}, 0.6},
                  {"desk", {2.2, -0.6, 0}, {2.8, 0.6, 0.74}, 0.55}};
    const Eigen::Isometry3d pose = hsm::sim::LookAt({6, 0, 1.3}, {0, 0, 1.3});
    const std::vector<std::vector<hsm::sim::JointsWorld>> scenes = {
        {at(1.0, 0.2)},
        {at(2.5, -0.3, 1.75), at(4.5, 0.4)},
        {at(1.5, 0.4), at(3.8, -0.5, 1.75)},
        {at(3.5, 0.0, 1.7)},  // behind the desk
        {at(2.0, 0.5, 1.7), at(2.8, -0.6), at(4.6, 0.1, 1.8)},
        {at(4.9, -0.2, 1.6)},
    };
    uint64_t k = 0;
    size_t people = 0;
    HumanDetector detector;
    for (const auto& p : scenes) {
      const hsm::sim::RenderedFrame r = hsm::sim::RenderFrame(
          d.cam, pose, p, hsm::sim::BodyShape{}, room, hsm::sim::DepthSensor{}, 7, k++);
      Frame f;
      f.bgr = r.bgr;
      f.depth_m = r.depth_m;
      people += detector.Detect(f.depth_m, f.bgr, d.cam).size();
      d.frames.push_back(std::move(f));
    }
    d.hog.emplace();
    d.label = std::to_string(d.frames.size()) + " frames at 1-5 m, " + std::to_string(people) +
              " detections";
    return d;
  }();
  return data;
}

std::string Fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void ReportFrameRate(benchmark::State& state, const Data& d) {
  const double frames = static_cast<double>(state.iterations()) * d.frames.size();
  state.SetItemsProcessed(static_cast<int64_t>(frames));
  state.counters["frames_per_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["s_per_frame"] =
      benchmark::Counter(frames, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(d.label);
}

void BM_DecodePngs(benchmark::State& state) {
  const Data& d = GetData();
  cv::Mat depth, bgr, depth_m;
  for (auto _ : state) {
    for (const Frame& f : d.frames) {
      bgr = hsm::io::DecodePngBytes(f.bgr_png, "bgr");
      depth = hsm::io::DecodePngBytes(f.depth_png, "depth");
      benchmark::DoNotOptimize(cv::countNonZero(depth));
      depth.convertTo(depth_m, CV_32F, 1.0 / d.cam.depth_scale);
      benchmark::DoNotOptimize(depth_m.data);
      benchmark::DoNotOptimize(bgr.data);
    }
  }
  ReportFrameRate(state, d);
}
BENCHMARK(BM_DecodePngs);

HumanDetector MakeDetector(const benchmark::State& state) {
  HumanDetectionOptions o;
  o.decimate = static_cast<int>(state.range(0));
  return HumanDetector(o);
}

void BM_Detect(benchmark::State& state) {
  const Data& d = GetData();
  HumanDetector detector = MakeDetector(state);
  for (auto _ : state) {
    for (const Frame& f : d.frames) {
      auto det = detector.Detect(f.depth_m, f.bgr, d.cam);
      benchmark::DoNotOptimize(det.data());
    }
  }
  ReportFrameRate(state, d);
}
BENCHMARK(BM_Detect)->ArgName("decimate")->Arg(kDefaultDecimate)->Arg(1);

// Detection and the HOG vector of every detection, over d's frames.
void DetectAndHog(benchmark::State& state, const Data& d, HumanDetector& detector) {
  std::vector<float> features;
  for (auto _ : state) {
    for (const Frame& f : d.frames) {
      for (const HumanDetection& h : detector.Detect(f.depth_m, f.bgr, d.cam)) {
        d.hog->Compute(f.depth_m, f.bgr, h, &features);
        benchmark::DoNotOptimize(features.data());
      }
    }
  }
  ReportFrameRate(state, d);
}

void BM_DetectAndHog(benchmark::State& state) {
  HumanDetector detector = MakeDetector(state);
  DetectAndHog(state, GetData(), detector);
}
BENCHMARK(BM_DetectAndHog)->ArgName("decimate")->Arg(kDefaultDecimate)->Arg(1);

// Detection + HOG on the office-range frames: the defaults (arg 0) and the thesis' detector
// (arg 1: 2 m cut, fixed counts, no shape checks), which finds only the people within 2 m.
void BM_DetectAndHogRange(benchmark::State& state) {
  HumanDetector detector(state.range(0) == 1 ? HumanDetectionOptions::Thesis()
                                             : HumanDetectionOptions{});
  DetectAndHog(state, GetRangeData(), detector);
}
BENCHMARK(BM_DetectAndHogRange)->ArgName("thesis")->Arg(0)->Arg(1);

// The console reporter, keeping each benchmark's frames/s for the summary.
class SummaryReporter : public hsm::bench::FrameRateReporter {
 public:
  void PrintSummary() const {
    const auto get = [&](const std::string& name) { return FramesPerS(name); };
    const std::string dflt = "/decimate:" + std::to_string(kDefaultDecimate);
    std::printf(
        "\nSummary (one core; targets: detection + HOG >= %.0f frames/s and <= %.0fx the PNG "
        "decoding time):\n",
        kTargetFramesPerS, kTargetDecodeRatio);
    const auto decode = get("BM_DecodePngs");
    if (decode)
      std::printf("  %-28s %7.0f frames/s  %6.3f ms/frame\n", "decode PNGs", *decode,
                  1e3 / *decode);
    for (const char* bm : {"BM_Detect", "BM_DetectAndHog"}) {
      const auto v = get(bm + dflt), base = get(std::string(bm) + "/decimate:1");
      if (v)
        std::printf("  %-28s %7.0f frames/s  %6.3f ms/frame\n", (bm + 3 + dflt).c_str(), *v,
                    1e3 / *v);
      if (base)
        std::printf("  %-28s %7.0f frames/s  %6.3f ms/frame%s\n",
                    (std::string(bm + 3) + "/decimate:1").c_str(), *base, 1e3 / *base,
                    v ? (", " + Fixed(*v / *base, 1) + "x slower than decimate " +
                         std::to_string(kDefaultDecimate))
                            .c_str()
                      : "");
    }
    const auto range = get("BM_DetectAndHogRange/thesis:0");
    const auto range_thesis = get("BM_DetectAndHogRange/thesis:1");
    if (range)
      std::printf("  %-28s %7.0f frames/s  %6.3f ms/frame (1-5 m, %s the %.0f frames/s target)\n",
                  "DetectAndHogRange", *range, 1e3 / *range,
                  *range >= kTargetFramesPerS ? "MEETS" : "MISSES", kTargetFramesPerS);
    if (range && range_thesis)
      std::printf("  %-28s %7.0f frames/s  %6.3f ms/frame (the defaults take %.2fx its time)\n",
                  "DetectAndHogRange/thesis", *range_thesis, 1e3 / *range_thesis,
                  *range_thesis / *range);
    if (const auto v = get("BM_DetectAndHog" + dflt)) {
      std::printf("  detection + HOG: %.0f frames/s, %s the %.0f frames/s target", *v,
                  *v >= kTargetFramesPerS ? "MEETS" : "MISSES", kTargetFramesPerS);
      if (decode)
        std::printf("; %.2fx the decoding time, %s the %.0fx target", *decode / *v,
                    *decode / *v <= kTargetDecodeRatio ? "MEETS" : "MISSES", kTargetDecodeRatio);
      std::printf("\n");
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(0);  // one core: OpenCV's own threads off (HOG, colour conversion)
  return hsm::bench::RunWithSummary<SummaryReporter>(argc, argv);
}
