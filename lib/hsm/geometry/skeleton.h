#pragma once
// The one skeleton model of hsm: the 15 NITE joints, positions in millimetres in the sensor's
// frame, a confidence per joint. Every reader (CAD-60, KARD, Florence, UTKinect, hsm JSONL) maps
// its joints onto this model; "left" and "right" are the person's own (anatomical) sides, so in
// a right-handed sensor frame with y up and the person facing the sensor (-z), the left joints
// have the smaller x.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hsm::geometry {

enum class Joint : int {
  kHead = 0,
  kNeck,
  kTorso,
  kLeftShoulder,
  kLeftElbow,
  kLeftHand,
  kRightShoulder,
  kRightElbow,
  kRightHand,
  kLeftHip,
  kLeftKnee,
  kLeftFoot,
  kRightHip,
  kRightKnee,
  kRightFoot,
};
inline constexpr int kJointCount = 15;

// "head", "neck", "torso", "left_shoulder", ..., "right_foot" (the enum order).
std::string_view JointName(Joint j);
// The joint named `name`, or nullopt.
std::optional<Joint> JointFromName(std::string_view name);

struct Skeleton {
  std::array<Eigen::Vector3d, kJointCount> position_mm;  // sensor frame, millimetres
  std::array<float, kJointCount> confidence;             // 0 (lost / guessed) .. 1 (tracked)

  Skeleton() {
    for (auto& p : position_mm) p.setZero();
    confidence.fill(1.0f);
  }
  const Eigen::Vector3d& operator[](Joint j) const { return position_mm[static_cast<int>(j)]; }
  Eigen::Vector3d& operator[](Joint j) { return position_mm[static_cast<int>(j)]; }
  float Confidence(Joint j) const { return confidence[static_cast<int>(j)]; }
};

// One person's track: the frames of one recording (a file of a dataset, or one track id of an
// hsm skeleton log).
struct SkeletonSequence {
  std::string id;        // unique within a data set, e.g. the file stem ("a15_s03_e02_realworld")
  std::string source;    // file the frames came from
  std::string person;    // subject / person id ("s03"); "" when unknown
  std::string activity;  // the data set's activity label ("phone_call"); "" when unknown
  std::vector<Skeleton> frames;
  std::vector<double> time_s;      // per frame, seconds from the sequence's start (non-decreasing)
  std::vector<long> frame_number;  // per frame, the number in the source (0-based when the
                                   // source has none)
  Eigen::Vector3d up_hint{0, 1, 0};  // the data set's "up" convention in the sensor frame
  double t0_s = 0;                   // absolute start time (seconds), when the source has one
};

}  // namespace hsm::geometry
