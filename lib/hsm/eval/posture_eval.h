#pragma once
// Sitting / standing accuracy of the posture rules (perception/skeleton_features.h) on skeleton
// data sets whose activities say the posture, and the leave-one-data-set-out choice of each
// rule's threshold.
//
// Truth from the activity (a label mapping, io/timeline.h, onto standing / sitting /
// sitting_down / standing_up, null = no truth): every frame of a standing or sitting activity;
// the first and last `edge_fraction` of a sitting_down clip (standing, then sitting) or of a
// standing_up clip (sitting, then standing), whose middle is the transition. Invalid frames
// are not scored.
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/perception/feature_table.h"
#include "hsm/perception/skeleton_features.h"

namespace hsm::eval {

struct PostureTruthSet {
  std::string name;                // e.g. "kard"
  perception::FeatureTable table;  // from `hsm extract skeleton`
  std::string truth;               // label mapping YAML: activity -> posture truth
};

struct PostureScore {
  long sitting = 0, sitting_right = 0;    // truth-sitting frames, and those called sitting
  long standing = 0, standing_right = 0;  // truth-standing frames, and those called standing
  double SittingRecall() const;           // NaN without truth-sitting frames
  double StandingRecall() const;
  double Balanced() const;  // mean of the recalls present
  Json ToJson() const;
};

// The truth of every scored frame: +1 sitting, 0 standing, -1 none (per table row).
std::vector<int> PostureTruth(const perception::FeatureTable& table, const std::string& truth,
                              double edge_fraction);

// Re-applies `opt`'s rule to the stored head height and thigh angle of each frame.
PostureScore ScorePosture(const perception::FeatureTable& table, const std::vector<int>& truth,
                          const perception::SkeletonFeatureOptions& opt);

struct PostureRuleResult {
  std::string rule;       // "head_height" or "legs"
  std::string parameter;  // "sitting_head_height_mm" or "sitting_thigh_angle_deg"
  std::vector<double> grid;
  double default_value = 0;                      // the configured value
  std::vector<PostureScore> at_default;          // per set
  std::vector<double> chosen;                    // per held-out set: chosen on the others
  std::vector<PostureScore> held_out;            // per set, at its chosen value
  std::vector<std::vector<PostureScore>> table;  // [set][grid index]
};

// Both rules on every set: at the configured values, and leave-one-data-set-out (each set's
// threshold is the grid value with the best mean balanced accuracy over the other sets; ties go
// to the value nearest the configured one). With one set, only the configured values are
// scored (`chosen` and `held_out` empty).
std::vector<PostureRuleResult> EvaluatePostureRules(const std::vector<PostureTruthSet>& sets,
                                                    const perception::SkeletonFeatureOptions& opt,
                                                    double edge_fraction);

}  // namespace hsm::eval
