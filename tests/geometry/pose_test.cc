// A camera's pose in a map (geometry/pose.h): its optical axes land where yaw, pitch and roll say.
#include "hsm/geometry/pose.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hsm::geometry {
namespace pose_test {

TEST(CameraInMap, LevelTiltedTurnedAndRolled) {
  const double d = M_PI / 180;
  // Level, facing +x: forward is +x, right is -y, down is -z.
  const Eigen::Isometry3d level = CameraInMap({1, 2, 1.3}, 0, 0);
  EXPECT_TRUE((level * Eigen::Vector3d(0, 0, 2)).isApprox(Eigen::Vector3d(3, 2, 1.3)));
  EXPECT_TRUE((level.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE((level.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));
  // 30 degrees down: a point 2 m ahead on the axis is 1 m lower.
  const Eigen::Isometry3d down = CameraInMap({0, 0, 1.3}, 0, 30 * d);
  EXPECT_TRUE(
      (down * Eigen::Vector3d(0, 0, 2)).isApprox(Eigen::Vector3d(2 * std::cos(30 * d), 0, 0.3)));
  // Facing +y (yaw 90): forward is +y, right is +x.
  const Eigen::Isometry3d left = CameraInMap({0, 0, 1}, 90 * d, 0);
  EXPECT_TRUE((left.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE((left.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitX()));
  // Rolled right side down: the optical right axis points partly down.
  const Eigen::Isometry3d rolled = CameraInMap({0, 0, 1}, 0, 0, 20 * d);
  EXPECT_LT((rolled.linear() * Eigen::Vector3d::UnitX()).z(), -0.3);
  EXPECT_TRUE((rolled.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));
}

}  // namespace pose_test
}  // namespace hsm::geometry
