#include "hsm/geometry/skeleton.h"

namespace hsm::geometry {
namespace {
constexpr std::array<std::string_view, kJointCount> kNames = {
    "head",      "neck",           "torso",       "left_shoulder", "left_elbow",
    "left_hand", "right_shoulder", "right_elbow", "right_hand",    "left_hip",
    "left_knee", "left_foot",      "right_hip",   "right_knee",    "right_foot"};
}  // namespace

std::string_view JointName(Joint j) { return kNames[static_cast<int>(j)]; }

std::optional<Joint> JointFromName(std::string_view name) {
  for (int i = 0; i < kJointCount; ++i)
    if (kNames[i] == name) return static_cast<Joint>(i);
  return std::nullopt;
}

}  // namespace hsm::geometry
