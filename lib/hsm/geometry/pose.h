#pragma once
// 2-D poses and angles (metres, radians).
#include <Eigen/Core>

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

}  // namespace hsm::geometry
