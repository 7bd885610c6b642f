#include "hsm/geometry/pose.h"

#include <cmath>

namespace hsm::geometry {

double WrapToPi(double a) {
  if (!std::isfinite(a)) return a;
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a < 0) a += 2 * M_PI;
  return a - M_PI;
}

Eigen::Isometry3d CameraInMap(const Eigen::Vector3d& position, double yaw_rad, double pitch_rad,
                              double roll_rad) {
  // Optical axes in a level body frame (x forward, y left, z up): right = -y, down = -z,
  // forward = x.
  Eigen::Matrix3d body_from_optical;
  body_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  // Roll about the forward axis (right side down for positive roll), then the downward tilt (a
  // positive turn about the left axis takes forward towards -z), then the heading.
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix() *
      Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()).toRotationMatrix() * body_from_optical;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = position;
  return t;
}

}  // namespace hsm::geometry
