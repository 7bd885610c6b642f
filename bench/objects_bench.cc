// Micro-benchmarks of object recognition on real Washington RGB-D crops, one core.
// Target: one crop's full descriptor (HSSD + intensity HSSL + depth HSSL) and its linear SVM
// prediction in <= 37 ms (100x faster than the thesis' 3.7 s per crop in MATLAB), beside VFH
// (PCL) + its SVM, the baseline, measured in the same run.
//  * BM_Full: learn::ObjectClassifier::Predict with blocks hssd, intensity, depth (the default
//    model of hsm train objects): maps, sparse codes, pooling, SVM;
//  * BM_Block/<channel>: one block alone (hssd, intensity, depth);
//  * BM_Vfh: the VFH-only classifier's Predict (PCL normals within 3 cm, VFH, SVM);
//  * BM_FullTwoLayers: BM_Full with §4.1.1.1's second layer (recognition.layers 2);
//  * BM_LearnDictionaries: learning the three dictionaries from the training views (one
//    iteration; reported in seconds).
// Views: every 10th view of apple_1, apple_2, ball_1, ball_2 under $HSM_DATA/objects/uw-rgbd
// (default ../shared/data) to train on, every 10th of apple_3 and ball_3 to predict; the
// benchmark stops with a message when the data is not there. OpenCV runs single-threaded.
// Run: build/objects_bench [--benchmark_min_time=0.5]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "hsm/io/washington_crop.h"
#include "hsm/learn/object_classifier.h"
#include "summary_main.h"

namespace {

constexpr double kTargetMs = 37;
constexpr double kThesisMs = 3700;

struct Data {
  std::vector<hsm::io::PointCloud> train, test;
  std::vector<const hsm::io::PointCloud*> train_ptrs;
  std::vector<std::string> train_names;
  std::vector<int> train_labels;
  bool ok = false;
};

const Data& GetData() {
  static const Data d = [] {
    Data d;
    const char* env = std::getenv("HSM_DATA");
    const std::string root = std::string(env && *env ? env : "../shared/data") + "/objects/uw-rgbd";
    if (!std::filesystem::exists(root + "/apple/apple_3")) return d;
    int k = 0;
    for (const auto& p : hsm::io::FindWashingtonViews(root)) {
      const std::string inst = std::filesystem::path(p).parent_path().filename().string();
      if (k++ % 10 != 0) continue;
      const bool test = inst == "apple_3" || inst == "ball_3";
      const bool train =
          inst == "apple_1" || inst == "apple_2" || inst == "ball_1" || inst == "ball_2";
      if (!test && !train) continue;
      hsm::io::WashingtonView v = hsm::io::ReadWashingtonView(p);
      if (test) {
        d.test.push_back(std::move(v.cloud));
      } else {
        d.train_labels.push_back(v.category == "apple" ? 0 : 1);
        d.train_names.push_back(p);
        d.train.push_back(std::move(v.cloud));
      }
    }
    for (const auto& c : d.train) d.train_ptrs.push_back(&c);
    d.ok = !d.train.empty() && !d.test.empty();
    return d;
  }();
  return d;
}

enum class Kind { kFull, kVfh, kTwoLayers };

const hsm::learn::ObjectClassifier& Model(Kind kind) {
  auto train = [](std::vector<std::string> blocks, int layers) {
    const Data& d = GetData();
    hsm::learn::ObjectDescriptorOptions o;
    o.layers = layers;
    return hsm::learn::ObjectClassifier::Train(d.train_ptrs, d.train_names, d.train_labels,
                                               {"apple", "ball"}, blocks, o, {}, {});
  };
  static const hsm::learn::ObjectClassifier full = train({"hssd", "intensity", "depth"}, 1);
  static const hsm::learn::ObjectClassifier baseline = train({"vfh"}, 1);
  if (kind == Kind::kFull) return full;
  if (kind == Kind::kVfh) return baseline;
  static const hsm::learn::ObjectClassifier two = train({"hssd", "intensity", "depth"}, 2);
  return two;
}

bool Skip(benchmark::State& state) {
  if (GetData().ok) return false;
  state.SkipWithError("no Washington views under $HSM_DATA/objects/uw-rgbd");
  return true;
}

void Predict(benchmark::State& state, Kind kind) {
  if (Skip(state)) return;
  const auto& m = Model(kind);
  const auto& test = GetData().test;
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.Predict(test[i % test.size()], "view"));
    ++i;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Full(benchmark::State& state) { Predict(state, Kind::kFull); }
BENCHMARK(BM_Full)->Unit(benchmark::kMillisecond);

void BM_Vfh(benchmark::State& state) { Predict(state, Kind::kVfh); }
BENCHMARK(BM_Vfh)->Unit(benchmark::kMillisecond);

void BM_FullTwoLayers(benchmark::State& state) { Predict(state, Kind::kTwoLayers); }
BENCHMARK(BM_FullTwoLayers)->Unit(benchmark::kMillisecond);

void BM_Block(benchmark::State& state) {
  if (Skip(state)) return;
  const auto channel = static_cast<hsm::learn::ObjectChannel>(state.range(0));
  const auto& m = Model(Kind::kFull);
  const auto& test = GetData().test;
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.descriptor.Block(test[i % test.size()], channel, "view"));
    ++i;
  }
  state.SetLabel(std::string(hsm::learn::ObjectChannelName(channel)));
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Block)->ArgName("channel")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_LearnDictionaries(benchmark::State& state) {
  if (Skip(state)) return;
  const Data& d = GetData();
  for (auto _ : state) {
    benchmark::DoNotOptimize(hsm::learn::ObjectDescriptor::Learn(
        d.train_ptrs, d.train_names,
        {hsm::learn::ObjectChannel::kSpin, hsm::learn::ObjectChannel::kIntensity,
         hsm::learn::ObjectChannel::kDepth},
        {}));
  }
  state.counters["views"] = static_cast<double>(d.train.size());
}
BENCHMARK(BM_LearnDictionaries)->Iterations(1)->Unit(benchmark::kSecond);

class SummaryReporter : public hsm::bench::FrameRateReporter {
 public:
  void PrintSummary() const {
    const auto full = FramesPerS("BM_Full"), vfh = FramesPerS("BM_Vfh");
    std::printf("\nSummary (one core; target: full descriptor + SVM <= %.0f ms per crop):\n",
                kTargetMs);
    if (full) {
      const double ms = 1e3 / *full;
      std::printf(
          "  HSSD + intensity + depth HSSL + SVM  %7.2f ms/crop: %s the %.0f ms target, "
          "%.0fx faster than the thesis' %.1f s\n",
          ms, ms <= kTargetMs ? "MEETS" : "MISSES", kTargetMs, kThesisMs / ms, kThesisMs / 1e3);
    }
    if (const auto two = FramesPerS("BM_FullTwoLayers")) {
      std::printf("  the same with the second layer       %7.2f ms/crop: %s the target\n",
                  1e3 / *two, 1e3 / *two <= kTargetMs ? "MEETS" : "MISSES");
    }
    if (vfh) std::printf("  VFH (PCL) + SVM, the baseline        %7.2f ms/crop\n", 1e3 / *vfh);
    if (full && vfh) {
      std::printf("  the full descriptor takes %.2fx the time of VFH\n", *vfh / *full);
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(0);
  return hsm::bench::RunWithSummary<SummaryReporter>(argc, argv);
}
