#pragma once
// A small synthetic skeleton feature table for the classifier and protocol tests: persons
// perform activities whose features differ clearly, with per-person offsets and seeded noise.
#include <cmath>
#include <string>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/perception/feature_table.h"

namespace hsm::testing {

struct SyntheticActivity {
  std::string name;
  double left_azimuth_deg;  // the feature that tells the activities apart
  double speed_mm_s;
  perception::Posture posture = perception::Posture::kStanding;
};

// persons x activities sequences ("<activity>_<person>"), `frames` frames each at 30 Hz.
// persons_for[a] (if given) limits activity a to its first persons_for[a] persons.
inline perception::FeatureTable SyntheticTable(int persons,
                                               const std::vector<SyntheticActivity>& acts,
                                               int frames, uint64_t seed = 7,
                                               const std::vector<int>& persons_for = {}) {
  perception::FeatureTable t;
  Rng rng(seed);
  for (int p = 0; p < persons; ++p) {
    const std::string person = "s0" + std::to_string(p + 1);
    const double offset = 4.0 * p;  // each person does it a little differently
    for (size_t a = 0; a < acts.size(); ++a) {
      if (!persons_for.empty() && p >= persons_for[a]) continue;
      std::vector<perception::SkeletonFeatures> f(frames);
      std::vector<long> num(frames);
      std::vector<double> time(frames);
      for (int i = 0; i < frames; ++i) {
        perception::SkeletonFeatures& x = f[i];
        x.left_r_mm = 500 + 40 * (rng.Uniform01() - 0.5);
        x.left_polar_deg = 90 + 20 * (rng.Uniform01() - 0.5);
        x.left_azimuth_deg = acts[a].left_azimuth_deg + offset + 10 * (rng.Uniform01() - 0.5);
        x.right_r_mm = 500 + 40 * (rng.Uniform01() - 0.5);
        x.right_polar_deg = 100 + 20 * (rng.Uniform01() - 0.5);
        x.right_azimuth_deg = -40 + 10 * (rng.Uniform01() - 0.5);
        x.head_lean_deg = 3 * (rng.Uniform01() - 0.5);
        x.back_lean_deg = 3 * (rng.Uniform01() - 0.5);
        x.speed_mm_s = acts[a].speed_mm_s + 10 * rng.Uniform01();
        x.posture = acts[a].posture;
        x.head_height_mm = x.posture == perception::Posture::kSitting ? 1100 : 1500;
        num[i] = i;
        time[i] = i / 30.0;
      }
      t.Add({acts[a].name + "_" + person, person, acts[a].name}, num, time, f);
    }
  }
  return t;
}

}  // namespace hsm::testing
