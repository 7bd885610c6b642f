// Meshes in the RGB-D renderer: a box drawn as 12 triangles gives the depth of the same box ray
// cast, its pixels in objects_mask; a person in front hides it; PlaceMesh stands a mesh on a
// point, turned and scaled.
#include <gtest/gtest.h>

#include <cmath>

#include "hsm/sim/rgbd_render.h"

namespace hsm::sim {
namespace mesh_render_test {

io::Mesh BoxMesh(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  io::Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                            i & 4 ? hi.z() : lo.z());
    m.colours.emplace_back(0.8f, 0.2f, 0.2f);
  }
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

io::CameraConfig Cam() {
  io::CameraConfig c;
  c.width = 160;
  c.height = 120;
  c.fx = c.fy = 131.25;
  c.cx = 79.5;
  c.cy = 59.5;
  return c;
}

TEST(RgbdRenderMesh, ATriangleBoxHasTheDepthOfTheRayCastBox) {
  DepthSensor exact;
  exact.noise = false;
  const Eigen::Vector3f lo(1.0f, -0.2f, 0), hi(1.4f, 0.2f, 0.4f);
  const Eigen::Isometry3d pose = LookAt({0, 0.3, 0.9}, {1.2, 0, 0.2});
  OfficeScene boxes;
  boxes.boxes.push_back({"box", lo.cast<double>(), hi.cast<double>(), 0.5, {}});
  OfficeScene mesh;
  mesh.meshes.push_back(PlaceMesh(BoxMesh(lo, hi), {1.2, 0, 0}, 0, 1, "box"));
  const RenderedFrame a = RenderFrame(Cam(), pose, {}, {}, boxes, exact, 1, 0);
  const RenderedFrame b = RenderFrame(Cam(), pose, {}, {}, mesh, exact, 1, 0);
  int on = 0, same = 0, masked = 0;
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      const float za = a.depth_m.at<float>(v, u), zb = b.depth_m.at<float>(v, u);
      const bool object = b.objects_mask.at<uint8_t>(v, u) == 1;
      masked += object;
      if (!(za > 0 && zb > 0)) continue;
      ++on;
      same += std::abs(za - zb) < 1e-4f;
    }
  }
  EXPECT_GT(masked, 1000);
  EXPECT_GT(on, 10000);
  EXPECT_GE(same, on - 20);  // a few pixels on the box's silhouette may differ
  EXPECT_EQ(cv::countNonZero(a.objects_mask), 0);
}

TEST(RgbdRenderMesh, APersonInFrontHidesTheMesh) {
  DepthSensor exact;
  exact.noise = false;
  OfficeScene mesh;
  mesh.meshes.push_back(
      PlaceMesh(BoxMesh({-0.2f, -0.2f, 0}, {0.2f, 0.2f, 0.4f}), {2.0, 0, 0}, 0, 1, "box"));
  const Eigen::Isometry3d pose = LookAt({0, 0, 0.5}, {2, 0, 0.2});
  const RenderedFrame alone = RenderFrame(Cam(), pose, {}, {}, mesh, exact, 1, 0);
  const RenderedFrame hidden =
      RenderFrame(Cam(), pose, {StandingPose(1.2, 0)}, {}, mesh, exact, 1, 0);
  EXPECT_LT(cv::countNonZero(hidden.objects_mask), cv::countNonZero(alone.objects_mask) / 2);
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      EXPECT_FALSE(hidden.mask.at<uint8_t>(v, u) && hidden.objects_mask.at<uint8_t>(v, u));
    }
  }
}

TEST(RgbdRenderMesh, PlaceMeshStandsTheMeshOnItsBase) {
  const io::Mesh m = BoxMesh({1, 2, -0.1f}, {1.2f, 2.4f, 0.1f});
  const SceneMesh s = PlaceMesh(m, {5, 6, 0.7}, M_PI / 2, 2, "b");
  Eigen::Vector3f lo = s.vertices[0], hi = lo;
  for (const auto& v : s.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  // 0.2 x 0.4 x 0.2 scaled by 2 and turned 90 degrees: 0.8 along x, 0.4 along y, base at 0.7.
  EXPECT_NEAR(hi.x() - lo.x(), 0.8, 1e-5);
  EXPECT_NEAR(hi.y() - lo.y(), 0.4, 1e-5);
  EXPECT_NEAR(lo.z(), 0.7, 1e-5);
  EXPECT_NEAR(hi.z(), 1.1, 1e-5);
  EXPECT_NEAR(0.5 * (lo.x() + hi.x()), 5, 1e-5);
  EXPECT_NEAR(0.5 * (lo.y() + hi.y()), 6, 1e-5);
}

}  // namespace mesh_render_test
}  // namespace hsm::sim
