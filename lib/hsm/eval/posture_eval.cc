#include "hsm/eval/posture_eval.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hsm/core/error.h"
#include "hsm/io/timeline.h"

namespace hsm::eval {
namespace {

using perception::PostureRule;
using perception::SkeletonFeatureOptions;

// The posture truth labels, in the order the mapping's `labels` must list them.
enum Truth { kStanding = 0, kSitting = 1, kSittingDown = 2, kStandingUp = 3 };
const std::vector<std::string> kTruthLabels = {"standing", "sitting", "sitting_down",
                                               "standing_up"};

double Ratio(long right, long n) {
  return n > 0 ? static_cast<double>(right) / n : std::numeric_limits<double>::quiet_NaN();
}

Json Number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

double PostureScore::SittingRecall() const { return Ratio(sitting_right, sitting); }
double PostureScore::StandingRecall() const { return Ratio(standing_right, standing); }
double PostureScore::Balanced() const {
  const double a = SittingRecall(), b = StandingRecall();
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return 0.5 * (a + b);
}

Json PostureScore::ToJson() const {
  return {{"sitting_frames", sitting},
          {"standing_frames", standing},
          {"sitting_recall", Number(SittingRecall())},
          {"standing_recall", Number(StandingRecall())},
          {"balanced_accuracy", Number(Balanced())}};
}

std::vector<int> PostureTruth(const perception::FeatureTable& table, const std::string& truth,
                              double edge_fraction) {
  HSM_CHECK(edge_fraction > 0 && edge_fraction <= 0.5, UsageError,
            "the edge fraction must be in (0, 0.5], got ", edge_fraction);
  std::vector<std::string> activities;
  for (const auto& s : table.sequences) activities.push_back(s.activity);
  std::sort(activities.begin(), activities.end());
  activities.erase(std::unique(activities.begin(), activities.end()), activities.end());
  const io::LabelMapping m = io::LoadLabelMapping(truth, activities, true);
  HSM_CHECK(m.to.names() == kTruthLabels, ConfigError, truth,
            ": a posture truth mapping lists `labels: [standing, sitting, sitting_down, "
            "standing_up]`");
  std::vector<int> kind(table.sequences.size(), -1);
  for (size_t i = 0; i < table.sequences.size(); ++i) {
    const auto it =
        std::lower_bound(activities.begin(), activities.end(), table.sequences[i].activity);
    kind[i] = m.index[static_cast<size_t>(it - activities.begin())];
  }
  std::vector<int> out(table.rows.size(), -1);
  size_t a = 0;
  while (a < table.rows.size()) {
    size_t b = a;
    while (b < table.rows.size() && table.rows[b].sequence == table.rows[a].sequence) ++b;
    const int k = kind[static_cast<size_t>(table.rows[a].sequence)];
    const size_t n = b - a;
    const size_t edge = std::max<size_t>(1, static_cast<size_t>(std::floor(n * edge_fraction)));
    for (size_t i = a; i < b; ++i) {
      if (!table.rows[i].features.valid) continue;
      const size_t pos = i - a;
      if (k == kStanding || k == kSitting) {
        out[i] = k;
      } else if (k == kSittingDown || k == kStandingUp) {
        const bool first = pos < edge, last = pos >= n - edge;
        if (first == last) continue;  // the transition (or a clip too short to have one)
        out[i] = (k == kSittingDown) == last ? kSitting : kStanding;
      }
    }
    a = b;
  }
  return out;
}

PostureScore ScorePosture(const perception::FeatureTable& table, const std::vector<int>& truth,
                          const SkeletonFeatureOptions& opt) {
  HSM_CHECK(truth.size() == table.rows.size(), UsageError, "posture truth of ", truth.size(),
            " frames for a table of ", table.rows.size());
  PostureScore s;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] < 0) continue;
    const bool sitting =
        perception::ClassifyPosture(table.rows[i].features, opt) == perception::Posture::kSitting;
    if (truth[i] == kSitting) {
      ++s.sitting;
      s.sitting_right += sitting;
    } else {
      ++s.standing;
      s.standing_right += !sitting;
    }
  }
  return s;
}

std::vector<PostureRuleResult> EvaluatePostureRules(const std::vector<PostureTruthSet>& sets,
                                                    const SkeletonFeatureOptions& opt,
                                                    double edge_fraction) {
  HSM_CHECK(!sets.empty(), UsageError, "no data set to score postures on");
  std::vector<std::vector<int>> truths;
  for (const auto& s : sets) truths.push_back(PostureTruth(s.table, s.truth, edge_fraction));
  std::vector<PostureRuleResult> out(2);
  out[0].rule = "head_height";
  out[0].parameter = "sitting_head_height_mm";
  out[0].default_value = opt.sitting_head_height_mm;
  for (double v = 1000; v <= 1600; v += 50) out[0].grid.push_back(v);
  out[1].rule = "legs";
  out[1].parameter = "sitting_thigh_angle_deg";
  out[1].default_value = opt.sitting_thigh_angle_deg;
  for (double v = 20; v <= 70; v += 5) out[1].grid.push_back(v);
  for (PostureRuleResult& r : out) {
    SkeletonFeatureOptions o = opt;
    o.posture_rule = r.rule == "legs" ? PostureRule::kLegs : PostureRule::kHeadHeight;
    const auto with = [&](double v) {
      SkeletonFeatureOptions x = o;
      (r.rule == "legs" ? x.sitting_thigh_angle_deg : x.sitting_head_height_mm) = v;
      return x;
    };
    for (size_t s = 0; s < sets.size(); ++s) {
      r.at_default.push_back(ScorePosture(sets[s].table, truths[s], with(r.default_value)));
      r.table.emplace_back();
      for (double v : r.grid) r.table[s].push_back(ScorePosture(sets[s].table, truths[s], with(v)));
    }
    if (sets.size() < 2) continue;
    for (size_t held = 0; held < sets.size(); ++held) {
      size_t best = 0;
      double best_score = -1;
      for (size_t g = 0; g < r.grid.size(); ++g) {
        double sum = 0;
        int n = 0;
        for (size_t s = 0; s < sets.size(); ++s) {
          if (s == held) continue;
          const double b = r.table[s][g].Balanced();
          if (std::isnan(b)) continue;
          sum += b;
          ++n;
        }
        const double score = n > 0 ? sum / n : -1;
        const bool nearer =
            std::abs(r.grid[g] - r.default_value) < std::abs(r.grid[best] - r.default_value);
        if (score > best_score + 1e-12 || (std::abs(score - best_score) <= 1e-12 && nearer)) {
          best = g;
          best_score = score;
        }
      }
      r.chosen.push_back(r.grid[best]);
      r.held_out.push_back(r.table[held][best]);
    }
  }
  return out;
}

}  // namespace hsm::eval
