// Micro-benchmarks of skeleton feature extraction (hsm/perception/skeleton_features.h), one core.
// Target: >= 1 M frames/s for SequenceFeatures.
//  * BM_SequenceFeatures: SequenceFeatures (every frame's body frame, hand angles, leanings,
//    posture, then the trailing-window speed) on a real KARD recording and on a synthetic one;
//  * BM_FrameFeatures: FrameFeatures alone over the same frames (no speed, no allocation);
//  * BM_FeatureVector: FeatureVector (thesis / quantised) over the sequence's features;
//  * BM_CopySkeletonBaseline: the baseline from the same run, merely reading every frame's 15
//    joints once (their sum, in three independent chains: about what a copy of the frames
//    costs).
// Each reports frames_per_s (CPU time) and ns_per_frame; the end of the run prints a summary:
// each figure against the 1 M target and against the baseline.
// The KARD file: $HSM_DATA/skeletons/kard/a15_s01_e01_realworld.txt (phone call; the first
// *_realworld.txt of the folder when that one is absent), HSM_DATA defaulting to
// <source dir>/../shared/data, then ./../shared/data. Without it the kard variants are skipped
// with an error message and the synthetic ones still run.
// Run: build/skeleton_features_bench [--benchmark_min_time=0.5] [--benchmark_filter=Sequence]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hsm/geometry/skeleton.h"
#include "hsm/io/skeleton_reader.h"
#include "hsm/perception/skeleton_features.h"
#include "summary_main.h"

namespace {

namespace fs = std::filesystem;
using hsm::geometry::Joint;
using hsm::geometry::Skeleton;
using hsm::geometry::SkeletonSequence;
using hsm::perception::FeatureSet;
using hsm::perception::SkeletonFeatureOptions;
using hsm::perception::SkeletonFeatures;

constexpr double kTargetFramesPerS = 1e6;

enum class Source { kKard, kSynthetic };

// $HSM_DATA; else the source tree's sibling ../shared/data (this file is <source>/bench/...);
// else ../shared/data from the working folder.
fs::path DataDir() {
  if (const char* env = std::getenv("HSM_DATA"); env && *env) return env;
  const fs::path from_source =
      fs::path(__FILE__).parent_path().parent_path() / ".." / "shared" / "data";
  if (fs::exists(from_source / "skeletons" / "kard")) return from_source.lexically_normal();
  return fs::path("..") / "shared" / "data";
}

std::optional<fs::path> KardFile() {
  const fs::path dir = DataDir() / "skeletons" / "kard";
  const fs::path preferred = dir / "a15_s01_e01_realworld.txt";
  if (fs::exists(preferred)) return preferred;
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 14 && name.ends_with("_realworld.txt")) files.push_back(e.path());
  }
  if (files.empty()) return std::nullopt;
  return *std::min_element(files.begin(), files.end());
}

// 300 frames (10 s at 30 Hz) of a person standing and gesturing: both hands circling in front
// of the chest, a slow sway of the torso, a small deterministic jitter on every joint.
SkeletonSequence SyntheticSequence() {
  SkeletonSequence seq;
  seq.id = "synthetic";
  uint64_t state = 12345;
  auto jitter = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5) * 10.0;  // +-5 mm
  };
  for (int i = 0; i < 300; ++i) {
    const double t = i / 30.0;
    const Eigen::Vector3d base(100 * std::sin(0.3 * t), 0, 2500 + 200 * std::cos(0.2 * t));
    Skeleton s;
    s[Joint::kHead] = {0, 650, -20};
    s[Joint::kNeck] = {0, 480, 0};
    s[Joint::kTorso] = {0, 200, 0};
    s[Joint::kLeftShoulder] = {-180, 460, 0};
    s[Joint::kRightShoulder] = {180, 460, 0};
    s[Joint::kLeftElbow] = {-220, 180, -60};
    s[Joint::kRightElbow] = {220, 180, -60};
    s[Joint::kLeftHand] = {-150 + 80 * std::cos(2 * t), 250 + 80 * std::sin(2 * t), -300};
    s[Joint::kRightHand] = {150 + 80 * std::sin(1.5 * t), 250 + 80 * std::cos(1.5 * t), -300};
    s[Joint::kLeftHip] = {-100, 0, 0};
    s[Joint::kRightHip] = {100, 0, 0};
    s[Joint::kLeftKnee] = {-100, -450, -20};
    s[Joint::kRightKnee] = {100, -450, -20};
    s[Joint::kLeftFoot] = {-100, -900, 0};
    s[Joint::kRightFoot] = {100, -900, 0};
    for (auto& p : s.position_mm) p += base + Eigen::Vector3d(jitter(), jitter(), jitter());
    seq.frames.push_back(s);
    seq.time_s.push_back(t);
    seq.frame_number.push_back(i);
  }
  return seq;
}

struct Data {
  SkeletonSequence seq;
  Eigen::Vector3d up{0, 1, 0};
  SkeletonFeatureOptions opt;
  std::vector<SkeletonFeatures> features;
  std::string label;  // what the sequence is; empty: not available
  std::string error;  // why not
};

// Loaded once per source.
const Data& GetData(Source source) {
  static std::map<Source, Data> cache;
  if (auto it = cache.find(source); it != cache.end()) return it->second;
  Data d;
  if (source == Source::kSynthetic) {
    d.seq = SyntheticSequence();
    d.label = "synthetic";
  } else if (auto file = KardFile()) {
    try {
      auto seqs = hsm::io::ReadSkeletonFile(file->string(), hsm::io::SkeletonFormat::kKard);
      d.seq = std::move(seqs.at(0));
      d.label = file->filename().string();
    } catch (const std::exception& e) {
      d.error = std::string("cannot read ") + file->string() + ": " + e.what();
    }
  } else {
    d.error = "no KARD file in " + (DataDir() / "skeletons" / "kard").string() + " (set HSM_DATA)";
  }
  if (!d.label.empty()) {
    d.up = hsm::perception::EstimateUp(d.seq, d.opt).up;
    d.features = hsm::perception::SequenceFeatures(d.seq, d.up, d.opt);
    d.label += " (" + std::to_string(d.seq.frames.size()) + " frames)";
  }
  return cache.emplace(source, std::move(d)).first->second;
}

// Null when the source is missing (the benchmark is then skipped with the reason).
const Data* DataOrSkip(benchmark::State& state, Source source) {
  const Data& d = GetData(source);
  if (d.label.empty()) {
    state.SkipWithError(d.error.c_str());
    return nullptr;
  }
  return &d;
}

void ReportFrameRate(benchmark::State& state, const Data& d) {
  const double frames = static_cast<double>(state.iterations()) * d.seq.frames.size();
  state.counters["frames_per_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["ns_per_frame"] =
      benchmark::Counter(frames, benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
                         benchmark::Counter::kIs1000);
  state.SetLabel(d.label);
}

void BM_SequenceFeatures(benchmark::State& state, Source source) {
  const Data* d = DataOrSkip(state, source);
  if (!d) return;
  for (auto _ : state) {
    auto f = hsm::perception::SequenceFeatures(d->seq, d->up, d->opt);
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  ReportFrameRate(state, *d);
}
BENCHMARK_CAPTURE(BM_SequenceFeatures, kard, Source::kKard);
BENCHMARK_CAPTURE(BM_SequenceFeatures, synthetic, Source::kSynthetic);

void BM_FrameFeatures(benchmark::State& state, Source source) {
  const Data* d = DataOrSkip(state, source);
  if (!d) return;
  for (auto _ : state) {
    for (const Skeleton& s : d->seq.frames) {
      SkeletonFeatures f = hsm::perception::FrameFeatures(s, d->up, d->opt);
      benchmark::DoNotOptimize(f);
    }
  }
  ReportFrameRate(state, *d);
}
BENCHMARK_CAPTURE(BM_FrameFeatures, kard, Source::kKard);

void BM_FeatureVector(benchmark::State& state, FeatureSet set) {
  const Data* d = DataOrSkip(state, Source::kKard);
  if (!d) d = &GetData(Source::kSynthetic);
  const int dim = hsm::perception::FeatureDim(set);
  std::vector<double> out(d->features.size() * dim);
  for (auto _ : state) {
    double* o = out.data();
    for (const SkeletonFeatures& f : d->features) {
      hsm::perception::FeatureVector(f, set, d->opt.r_split_mm, std::span<double>(o, dim));
      o += dim;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  ReportFrameRate(state, *d);
  state.SetLabel(std::string(hsm::perception::FeatureSetName(set)) + ", " + d->label);
}
BENCHMARK_CAPTURE(BM_FeatureVector, thesis, FeatureSet::kThesis);
BENCHMARK_CAPTURE(BM_FeatureVector, quantised, FeatureSet::kQuantised);

// Baseline: read every coordinate of every frame once.
void BM_CopySkeletonBaseline(benchmark::State& state, Source source) {
  const Data* d = DataOrSkip(state, source);
  if (!d) return;
  for (auto _ : state) {
    Eigen::Vector3d sum[3] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                              Eigen::Vector3d::Zero()};  // three chains, not one long one
    for (const Skeleton& s : d->seq.frames)
      for (int j = 0; j < hsm::geometry::kJointCount; ++j) sum[j % 3] += s.position_mm[j];
    benchmark::DoNotOptimize(sum);
  }
  ReportFrameRate(state, *d);
}
BENCHMARK_CAPTURE(BM_CopySkeletonBaseline, kard, Source::kKard);
BENCHMARK_CAPTURE(BM_CopySkeletonBaseline, synthetic, Source::kSynthetic);

// The console reporter, keeping each benchmark's frames/s for the summary.
class SummaryReporter : public hsm::bench::FrameRateReporter {
 public:
  void PrintSummary() const {
    const auto get = [&](const std::string& name) { return FramesPerS(name); };
    std::printf("\nSummary (one core; target %.0f M frames/s):\n", kTargetFramesPerS / 1e6);
    for (const char* src : {"kard", "synthetic"}) {
      const auto base = get(std::string("BM_CopySkeletonBaseline/") + src);
      for (const char* bm : {"BM_SequenceFeatures", "BM_FrameFeatures"}) {
        const auto v = get(std::string(bm) + "/" + src);
        if (!v) continue;
        std::printf("  %-30s %8.2f M frames/s  %-8s", (std::string(bm) + "/" + src).c_str(),
                    *v / 1e6, *v >= kTargetFramesPerS ? "MEETS" : "MISSES");
        if (base)
          std::printf("  baseline copy %8.2f M frames/s, features cost %.1fx the baseline",
                      *base / 1e6, *base / *v);
        std::printf("\n");
      }
    }
    for (const char* set : {"thesis", "quantised"})
      if (const auto v = get(std::string("BM_FeatureVector/") + set))
        std::printf("  BM_FeatureVector/%-13s %8.2f M vectors/s\n", set, *v / 1e6);
  }
};

}  // namespace

int main(int argc, char** argv) { return hsm::bench::RunWithSummary<SummaryReporter>(argc, argv); }
