#pragma once
// 2-D poses and angles (metres, radians), and a camera's pose in a map.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hsm::geometry {

// Wraps an angle to [-pi, pi] (thesis eq. 2.2's wrap_to_pi).
double WrapToPi(double angle_rad);

struct Pose2 {
  double x = 0;      // metres
  double y = 0;      // metres
  double theta = 0;  // heading, radians, counter-clockwise from +x
  Eigen::Vector2d position() const { return {x, y}; }
  bool operator==(const Pose2&) const = default;
};

// A camera in a map (x, y on the floor, z up, metres): map_from_optical, which takes a point of
// the camera's optical frame (x right, y down, z forward) into the map. The camera's optical
// centre is at `position`; level, its optical axis points along the map heading yaw_rad
// (counter-clockwise from +x); then it is tilted down by pitch_rad (positive: looking down) and
// rolled by roll_rad about its optical axis (positive: its right side down).
Eigen::Isometry3d CameraInMap(const Eigen::Vector3d& position, double yaw_rad, double pitch_rad,
                              double roll_rad = 0);

}  // namespace hsm::geometry
