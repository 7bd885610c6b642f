#pragma once
// Evaluation of conversational-group detection (perception/group_detection.h) on the F-formation
// data sets (io/group_dataset.h), with the literature's metric and a leave-one-set-out
// cross-validation of the detector's parameters.
//
// Metric (Cristani et al. 2011, Setti et al. 2015): in a frame, a detected group G matches a
// ground-truth group H when |G n H| / max(|G|, |H|) >= T (compared with a 1e-9 tolerance, so
// 2 of 3 members pass T = 2/3). Matching is one-to-one (a maximum bipartite matching; for
// T > 1/2 every group can match at most one other anyway). Matched detections are true
// positives, unmatched detections false positives, unmatched ground-truth groups false
// negatives. Groups with fewer than 2 members are ignored on both sides. Only annotated frames
// count. Detection sees only the people present in the frame; ground-truth members the
// detector missed stay in their ground-truth groups (enlarging max(|G|, |H|)), so such groups
// are harder to match, as in the literature. Counts are pooled over the frames of a sequence
// and over the sequences of a set: precision = TP / (TP + FP), recall = TP / (TP + FN),
// F1 = 2 P R / (P + R) (0 / 0 counts as 1 for P and R, and F1 = 0 when P + R = 0). Two
// thresholds are reported: T = 2/3 (the usual figure) and T = 1 (every member right).
//
// Cross-validation. The data sets are the first folders of the sequence names: "coffeebreak"
// (seq1, seq2), "gdet" (s1, s2, s3, s5, s6), "synth". Leave-one-set-out: for each held-out set,
// the parameters (method and its parameters, from a grid) that maximise the objective on the
// OTHER sets are chosen, and the held-out set is scored with them. The objective is the mean over
// sets of (F1 at T = 2/3 + F1 at T = 1) / 2, so every set weighs the same whatever its size and
// both the loose and the strict figure count. Ties go to the earlier grid entry. The final
// parameters are chosen the same way on all sets (they are GroupDetectionOptions' defaults). The
// selection is run per grid (the proximity baseline, GCFF's energy, the full o-space method) and
// over all grids together ("best").
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/io/group_dataset.h"
#include "hsm/perception/group_detection.h"

namespace hsm::eval {

inline constexpr double kGroupLooseThreshold = 2.0 / 3.0;  // T = 2/3
inline constexpr double kGroupStrictThreshold = 1.0;       // T = 1

struct GroupCounts {
  long tp = 0, fp = 0, fn = 0;
  double Precision() const;  // TP / (TP + FP); 1 when nothing was detected
  double Recall() const;     // TP / (TP + FN); 1 when there is nothing to find
  double F1() const;         // 2 P R / (P + R); 0 when P + R = 0
  GroupCounts& operator+=(const GroupCounts& o);
};

// |G n H| / max(|G|, |H|) >= threshold - 1e-9 (members sorted or not; ids distinct).
bool GroupsMatch(const std::vector<int>& detected, const std::vector<int>& truth, double threshold);

// TP / FP / FN of one frame at `threshold` in (0, 1] (ConfigError otherwise), one-to-one.
GroupCounts MatchGroups(const perception::Groups& detected, const perception::Groups& truth,
                        double threshold);

struct GroupScore {
  GroupCounts loose;   // T = 2/3
  GroupCounts strict;  // T = 1
  GroupScore& operator+=(const GroupScore& o);
  Json ToJson() const;  // {"t2_3": {tp, fp, fn, precision, recall, f1}, "t1": {...}}
};

// Score of one frame's detections against its ground truth.
GroupScore ScoreFrame(const perception::Groups& detected, const perception::Groups& truth);

// Detects the frames of `seq` in order with perception::DetectGroupsSequence (causal: the temporal
// prior sees the previous frame's detections, annotated or not) and pools the scores of the
// annotated frames.
GroupScore EvaluateGroupSequence(const io::GroupSequence& seq,
                                 const perception::GroupDetectionOptions& options);

struct GroupSet {
  std::string name;  // first folder of the sequence names, e.g. "coffeebreak"
  std::vector<io::GroupSequence> sequences;
  // The recording the set comes from (empty = its own name): a modified copy of a set (e.g. its
  // headings perturbed) names the original, and leaves the training sets with it.
  std::string recording;
  const std::string& Recording() const { return recording.empty() ? name : recording; }
};
// Groups sequences by the first component of their names, sets in order of first appearance.
std::vector<GroupSet> GroupSetsOf(std::vector<io::GroupSequence> sequences);
// LoadGroupSequences(root) grouped into sets.
std::vector<GroupSet> LoadGroupSets(const std::string& root,
                                    const io::GroupReadOptions& options = {});

// Resamples every sequence `factor` times as densely, as a tracker running faster than the
// annotation rate would see it: frame t becomes frame factor * t, and between two consecutive
// frames factor - 1 frames are inserted in which everyone present in both moves linearly and
// turns along the shorter arc; someone present in only one of them is there for the half of
// the gap next to it. Annotations stay on the original frames. factor 1 leaves the sets as they
// are; UsageError for factor < 1.
void ResampleSequences(std::vector<GroupSet>* sets, int factor);

// Adds heading noise to every person of every frame: theta += von Mises(0, kappa) with
// kappa = 1 / sigma_rad^2 (for small sigma the circular standard deviation is about sigma_rad),
// drawn from one stream seeded by `seed` in set, sequence, frame and file order, so a seed
// gives the same noisy copy. A body-orientation tracker is this noisy, the development sets
// are not (their headings lie on a pi/2 or pi/12 grid). sigma_rad = 0 leaves the sets as they
// are; UsageError for a negative or non-finite sigma.
void PerturbHeadings(std::vector<GroupSet>* sets, double sigma_rad, uint64_t seed);

// A named list of candidate parameter sets.
struct GroupGrid {
  std::string name;
  std::vector<perception::GroupDetectionOptions> candidates;
};
// The grids of the protocol (3240 candidates with the default smoothing list, about 20 s on 2
// cores):
//   "proximity"  the thesis baseline: sigma_d x sigma_a x threshold (6 x 6 x 8);
//   "gcff"       o-space voting with GCFF's energy only (no crowding prior, no facing
//                constraint): stride x mdl x visibility (6 x 6 x 2), an ablation;
//   "ospace"     the full method: stride x mdl x visibility x crowding exponent x temporal bonus
//                x heading smoothing (6 x 6 x 2 x 5 x 4 x n; the bonus 0, 0.2, 0.4, 0.8 m^2, 0 =
//                frames independent; the smoothing windows given, default 1 (none) and 5
//                frames), the facing constraint at its default.
// ConfigError for an empty smoothing list.
std::vector<GroupGrid> DefaultGroupGrids(const std::vector<int>& heading_smoothing_frames = {1, 5});

struct GroupCvOptions {
  int threads = 2;               // worker threads for the grid (results do not depend on it)
  std::vector<GroupGrid> grids;  // empty = DefaultGroupGrids(heading_smoothing_frames)
  std::vector<int> heading_smoothing_frames = {1, 5};
};

struct GroupFold {
  std::string held_out;                                       // set name
  perception::GroupDetectionOptions chosen;                   // selected on the other sets
  double train_objective = 0;                                 // its objective on the other sets
  GroupScore held_out_score;                                  // pooled over the held-out set
  std::vector<std::pair<std::string, GroupScore>> sequences;  // per held-out sequence
};

struct GroupMethodCv {
  std::string method;                              // a grid's name, or "best" (all grids together)
  std::vector<GroupFold> folds;                    // one per set, in set order
  GroupScore pooled_held_out;                      // the folds' held-out counts pooled
  perception::GroupDetectionOptions final_choice;  // selected on all sets
  double final_objective = 0;
  std::vector<std::pair<std::string, GroupScore>> final_scores;  // per set, in-sample
};

struct GroupCvResult {
  std::vector<std::string> sets;
  std::vector<GroupMethodCv> methods;  // one per grid, then "best"
  long candidates = 0;                 // grid entries evaluated
  double seconds = 0;                  // wall time (not in the JSON: reports stay deterministic)
};

// Runs the protocol above; a set is scored with the parameters chosen on the sets of the other
// recordings (GroupSet::Recording). DataError when fewer than two recordings are given (nothing
// to hold out)
// or a set has no annotated frame; ConfigError for a bad or empty grid.
GroupCvResult RunGroupCrossValidation(const std::vector<GroupSet>& sets,
                                      const GroupCvOptions& options = {});

// {"format": "hsm.groups-eval", "version": 1, "hsm_version", "metric", "protocol", "sets": [...],
//  "candidates": n, "methods": [{"method", "folds": [{"held_out": set, "chosen": options,
//  "train_objective", "held_out_score": score, "sequences": {name: score}}], "pooled_held_out":
//  score, "final": {"chosen", "objective", "sets_in_sample": {set: score}}}]}, score =
//  GroupScore::ToJson(). Deterministic (no timings).
Json GroupCvToJson(const GroupCvResult& r);
// Markdown: held-out P / R / F1 per set and method at both thresholds, chosen parameters.
std::string GroupCvMarkdown(const GroupCvResult& r);

}  // namespace hsm::eval
