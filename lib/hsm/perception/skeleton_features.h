#pragma once
// Skeleton-based context features of thesis §2.4.1 / §4.1.2.4 (Fig. 2-7, Fig. 4-10, Fig. 4-11):
// the 9 values
//   left hand (r, θp, θa), right hand (r, θp, θa), head leaning, back leaning, speed
// plus the posture (sitting / standing from the head height above the feet).
//
// Body-centred frame (Fig. 2-7 a, Fig. 4-10). Origin: midway between the shoulders.
//   v3 ("vertical") = the back, torso -> neck;
//   v1 = the shoulder line pointing to the person's LEFT, made orthogonal to v3;
//   v2 = forward = v1 x v3 (the way the chest faces).
//   r  = distance of the hand from the origin (mm);
//   θp = polar angle in the v1-v2 plane, [0°, 360°), 0 on v1 and increasing towards v2, i.e.
//        clockwise seen from above the head (left 0°, front 90°, right 180°, behind 270°);
//   θa = elevation above the v1-v2 plane, [-90°, 90°], positive towards the head.
// This reading reproduces the values printed in Fig. 4-11 once one notes that its "LH/RH" are
// seen from the observer's side (its LH is the person's right hand): "normal sitting" has the
// hands in front (θp about 25° and 109°) and below the shoulders (θa < 0); "hands on head" has
// them beside and slightly behind the head (θp about 203° and 336°, θa about 61°).
//
// Head leaning (Fig. 2-7 b): signed angle between the neck (neck -> head) and the back
// (torso -> neck) in the body's sagittal plane (v2, v3), forward positive.
// Back leaning (Fig. 2-7 c): signed angle between the back and the global vertical ("up") in
// the vertical plane through the body's forward direction, forward positive (relaxing people
// lean back: negative).
// Speed (eq. 2.13's |v|): displacement of the torso over a trailing window of
// `speed_window_s` divided by the time it spans (mm/s), between frames whose torso is
// confident; the frames of a track's first window, which have no full past, all use the span
// from the first frame to one window later; a single-frame sequence has speed 0. A frame one
// window back (within 1 us) is inside the window, whatever rounding the frame times carry.
//
// "Up" is the sequence's vertical in the sensor frame: the data set's convention
// (`up: hint`, y for every supported set) or estimated from the legs (`up: legs`, see
// EstimateUp) when the camera is tilted. Sitting vs standing: the head's height above the
// lower foot along "up" against `sitting_head_height_mm`.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/geometry/skeleton.h"

namespace hsm::perception {

enum class UpMode { kHint, kLegs };
enum class Posture : int { kStanding = 0, kSitting = 1 };
// kHeadHeight: the thesis' rule, the head's height above the lower foot against an absolute
//   height (sitting_head_height_mm).
// kLegs: the body's own geometry: sitting when the thighs (hip -> knee, the mean of both) point
//   more than sitting_thigh_angle_deg away from "down" -- a standing thigh hangs near vertical, a
//   seated one near horizontal, whatever the person's size or where the sensor stands. Frames
//   whose hips, knees or feet are not confident fall back to kHeadHeight.
enum class PostureRule { kHeadHeight, kLegs };
std::string_view PostureName(Posture p);  // "standing", "sitting"

// The feature vector an SVM sees.
//   kThesis:    the 9 continuous values, in the order of SkeletonFeatures below;
//   kQuantised: §2.4.1's quantisation, one-hot per hand: r in 2 intervals (split at
//               `r_split_mm`), θp in 4 bins of 90° (from 0°), θa in 8 bins of 22.5° (from
//               -90°): 2 x 14 indicators, then head leaning, back leaning, speed (31 values).
//   kCartesian: hsm's variant: each hand's (r, θp, θa) as body-frame coordinates
//               (r cos θa cos θp, r cos θa sin θp, r sin θa), i.e. mm to the left, forward and
//               up of the shoulder midpoint, then head leaning, back leaning, speed (9 values).
//               The same information without θp's jump from 359° to 0° -- which falls right
//               where a hand hangs at the person's left side -- and without θp's arbitrariness
//               when the hand is straight above or below the origin.
//   kWindowed:  temporal: kCartesian's 9 values of the frame, then, over the trailing window of
//               its sequence (the frame itself and the sequence's earlier valid frames with
//               time in [t - window_s, t]), the min and max of each of the 6 hand coordinates
//               (left_x_min, left_x_max, left_y_min, ...) and the mean speed (22 values): what
//               the hands did over the recent past, which a single frame of a wave cannot show.
//               Causal, so usable online. Needs the sequence: see TableFeatureVector
//               (perception/feature_table.h); FeatureVector refuses it.
//   kBody:      kWindowed with every length in the person's own arm lengths instead of mm
//               (hand coordinates and their ranges / body_scale_mm, speeds in arm lengths per
//               second; the angles as they are), so that a child, a tall adult and a skeleton
//               model with other joint positions give the same values for the same gesture.
//               Needs the table's body columns (TableFeatureVector).
enum class FeatureSet { kThesis, kQuantised, kCartesian, kWindowed, kBody };
// "thesis", "quantised", "cartesian", "windowed", "body"; UsageError otherwise.
FeatureSet ParseFeatureSet(std::string_view name);
std::string_view FeatureSetName(FeatureSet f);

struct SkeletonFeatureOptions {
  double speed_window_s = 0.5;                    // seconds of the trailing speed window (> 0)
  double sitting_head_height_mm = 1350;           // head above the lower foot: below = sitting (mm)
  PostureRule posture_rule = PostureRule::kLegs;  // how sitting is told from standing
  double sitting_thigh_angle_deg = 45;  // legs rule: thighs further than this from "down" = sitting
  UpMode up = UpMode::kHint;            // where "up" comes from
  double up_max_tilt_deg = 45;  // `legs` estimates further than this from the hint fall back
  double min_confidence = 0.5;  // joints below it make the frame invalid (CAD-60 0/1 flags)
  double r_split_mm = 400;      // quantised r: [0, split) and [split, inf) (mm)

  void Check() const;
  Json ToJson() const;
};
// Reads the `skeleton_features` section; unknown keys are ConfigErrors.
SkeletonFeatureOptions ReadSkeletonFeatureOptions(const Config& c);

struct SkeletonFeatures {
  double left_r_mm = 0, left_polar_deg = 0, left_azimuth_deg = 0;
  double right_r_mm = 0, right_polar_deg = 0, right_azimuth_deg = 0;
  double head_lean_deg = 0, back_lean_deg = 0;
  double speed_mm_s = 0;
  double head_height_mm = 0;  // head above the lower foot along "up"
  // The legs and the body's size, for the posture rule and the body-normalised feature set:
  double thigh_angle_deg = 0;    // mean angle of the two thighs (hip -> knee) to "down", 0..180
  double hip_height_ratio = 0;   // hips' mean height above the lower foot / mean leg length
  bool legs_seen = false;        // hips, knees and feet confident: the two values above are real
  double shoulder_width_mm = 0;  // left to right shoulder
  double trunk_mm = 0;           // neck to torso
  double arm_mm = 0;  // mean over both arms of shoulder -> elbow -> hand; 0: elbows unconfident
  // The person's size (mm) that body-normalised lengths are divided by: the running median of
  // arm_mm over this and the sequence's earlier valid frames (SequenceFeatures; 0 for a lone
  // frame). The arm is what the hands' positions are measured against (its reach), and it is
  // the same chain of joints in every skeleton model.
  double body_scale_mm = 0;
  Posture posture = Posture::kStanding;
  bool valid = true;  // every joint used had confidence >= min_confidence and a sane geometry
};

inline constexpr int kThesisFeatureCount = 9;
int FeatureDim(FeatureSet set);
// Column names of the feature vector ("left_r_mm", ... / "left_r_near", ... /
// "left_x_min_mm", ...).
std::vector<std::string> FeatureNames(FeatureSet set);
// True for the feature sets computed from one frame alone (all but kWindowed and kBody).
bool IsPerFrame(FeatureSet set);
// Writes FeatureDim(set) values of one frame. UsageError for kWindowed and kBody, which need
// the frame's sequence (TableFeatureVector).
void FeatureVector(const SkeletonFeatures& f, FeatureSet set, double r_split_mm,
                   std::span<double> out);

struct UpEstimate {
  Eigen::Vector3d up{0, 1, 0};  // unit vector, sensor frame
  bool from_legs = false;       // false: the hint (asked for, or the fallback)
  double tilt_from_hint_deg = 0;
  std::string note;  // why the estimate fell back to the hint, if it did
};
// kHint: the sequence's up_hint. kLegs: the mean direction of the shanks (foot -> knee, both
// legs, frames whose four joints are confident): the shank is close to vertical whether the
// person stands, walks or sits on a chair, so its average is the floor normal. Falls back to
// the hint when fewer than 3 frames qualify or the estimate is more than up_max_tilt_deg away.
UpEstimate EstimateUp(const geometry::SkeletonSequence& seq, const SkeletonFeatureOptions& opt);

// The posture of one frame's features by opt.posture_rule (reads head_height_mm, legs_seen and
// thigh_angle_deg).
Posture ClassifyPosture(const SkeletonFeatures& f, const SkeletonFeatureOptions& opt);

// The features of one frame, without speed (needs the sequence); `up` is a unit vector.
SkeletonFeatures FrameFeatures(const geometry::Skeleton& s, const Eigen::Vector3d& up,
                               const SkeletonFeatureOptions& opt);

// The features of every frame of a sequence (speed included), in frame order.
std::vector<SkeletonFeatures> SequenceFeatures(const geometry::SkeletonSequence& seq,
                                               const Eigen::Vector3d& up,
                                               const SkeletonFeatureOptions& opt);

}  // namespace hsm::perception
