// Object descriptor inputs (perception/object_channels.h) and VFH (perception/vfh.h): spin
// images are the histogram the definition says and do not change when the scene turns; the maps
// have the documented size and whitening; VFH gives 308 finite values that tell shapes apart.
#include "hsm/perception/object_channels.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "hsm/core/error.h"
#include "hsm/perception/vfh.h"

namespace hsm::perception {
namespace object_channels_test {

// An organised w x h crop (f = 570 px, centre at the crop's middle) of a sphere of radius r at
// depth z0 in front of a wall at z0 + 0.2; label 1 on the sphere.
io::PointCloud SphereView(int w, int h, double r, double z0) {
  io::PointCloud c;
  c.width = w;
  c.height = h;
  const double f = 570;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3d d((x - w / 2.0 + 0.5) / f, (y - h / 2.0 + 0.5) / f, 1);
      const Eigen::Vector3d u = d.normalized(), centre(0, 0, z0);
      const double b = u.dot(centre), disc = b * b - (centre.squaredNorm() - r * r);
      double t = (z0 + 0.2) / u.z();
      uint32_t label = 0;
      if (disc >= 0) t = b - std::sqrt(disc), label = 1;
      const Eigen::Vector3d p = t * u;
      c.xyz.insert(c.xyz.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()),
                                 static_cast<float>(p.z())});
      c.rgb.push_back(label ? 0xff2020u : 0x808080u);
      c.label.push_back(label);
    }
  }
  return c;
}

TEST(SpinImage, PointsOnThePlaneOfTheNormalFallOnBetaZero) {
  std::vector<float> xyz;
  for (int i = -10; i <= 10; ++i) {
    for (int j = -10; j <= 10; ++j) xyz.insert(xyz.end(), {i * 0.002f, j * 0.002f, 0.5f});
  }
  const float p[3] = {0, 0, 0.5f}, n[3] = {0, 0, -1};
  std::vector<float> img(16 * 16);
  const int votes = SpinImage(xyz, p, n, 16, 0.05, img.data());
  EXPECT_EQ(votes, 21 * 21);
  double total = 0, middle = 0;
  for (int row = 0; row < 16; ++row) {
    for (int col = 0; col < 16; ++col) {
      total += img[row * 16 + col];
      if (row == 7 || row == 8) middle += img[row * 16 + col];
    }
  }
  EXPECT_NEAR(total, 1.0, 1e-5);   // every vote inside, weights summing to one each
  EXPECT_NEAR(middle, 1.0, 1e-5);  // beta = 0 sits between rows 7 and 8
}

TEST(SpinImage, DoesNotChangeWhenTheSceneTurns) {
  std::mt19937 g(1);
  std::uniform_real_distribution<float> u(-0.04f, 0.04f);
  std::vector<float> xyz;
  for (int i = 0; i < 300; ++i) xyz.insert(xyz.end(), {u(g), u(g), 0.6f + u(g)});
  const Eigen::Vector3f p(0.01f, -0.005f, 0.6f), n = Eigen::Vector3f(0.3f, -0.2f, -1).normalized();
  std::vector<float> a(256), b(256);
  SpinImage(xyz, p.data(), n.data(), 16, 0.05, a.data());
  // Any rotation about any axis, applied to the points, p and n alike.
  const Eigen::Matrix3f rot =
      Eigen::AngleAxisf(1.1f, Eigen::Vector3f(0.2f, 1, 0.4f).normalized()).toRotationMatrix();
  std::vector<float> turned;
  for (size_t i = 0; i < xyz.size(); i += 3) {
    const Eigen::Vector3f q = rot * Eigen::Vector3f(xyz[i], xyz[i + 1], xyz[i + 2]);
    turned.insert(turned.end(), {q.x(), q.y(), q.z()});
  }
  const Eigen::Vector3f p2 = rot * p, n2 = rot * n;
  SpinImage(turned, p2.data(), n2.data(), 16, 0.05, b.data());
  for (int i = 0; i < 256; ++i) EXPECT_NEAR(a[i], b[i], 1e-4) << i;
}

TEST(ObjectChannels, MapsHaveTheirSizeAndAreWhitened) {
  const io::PointCloud view = SphereView(70, 50, 0.04, 0.7);
  ObjectChannelOptions o;
  const ChannelMap d = DepthMap(view, o, "sphere");
  EXPECT_EQ(d.width, 64);
  EXPECT_EQ(d.height, 46);
  EXPECT_EQ(d.depth, 1);
  double mean = 0;
  for (float v : d.v) mean += v;
  EXPECT_NEAR(mean / d.v.size(), 0, 0.2);
  const ChannelMap g = IntensityMap(view, o, "sphere");
  EXPECT_EQ(g.width, 64);
  const ChannelMap s = SpinMap(view, o, "sphere");
  EXPECT_EQ(s.width, 24);
  EXPECT_EQ(s.height, 17);
  EXPECT_EQ(s.depth, 256);
  int valid = 0;
  for (size_t c = 0; c < s.valid.size(); ++c) {
    if (!s.valid[c]) continue;
    ++valid;
    double m = 0;
    for (int j = 0; j < 256; ++j) m += s.v[c * 256 + j];
    EXPECT_NEAR(m / 256, 0, 1e-4);  // each spin image minus its mean
  }
  // The sphere covers some of the crop, not all of it.
  EXPECT_GT(valid, 50);
  EXPECT_LT(valid, 24 * 17);
}

TEST(ObjectChannels, BadViewsAreErrorsNamingTheView) {
  ObjectChannelOptions o;
  io::PointCloud flat = SphereView(30, 30, 0.04, 0.7);
  flat.height = 1;
  flat.width = 900;
  EXPECT_THROW(DepthMap(flat, o, "v"), DataError);
  io::PointCloud none = SphereView(30, 30, 0.04, 0.7);
  std::fill(none.label.begin(), none.label.end(), 0u);
  try {
    SpinMap(none, o, "views/empty");
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("views/empty"), std::string::npos);
  }
  io::PointCloud grey = SphereView(30, 30, 0.04, 0.7);
  grey.rgb.clear();
  EXPECT_THROW(IntensityMap(grey, o, "v"), DataError);
  o.whiten_px = 4;
  EXPECT_THROW(o.Check(), ConfigError);
}

TEST(Vfh, GivesFiniteHistogramsThatTellShapesApart) {
  const io::PointCloud sphere = SphereView(80, 80, 0.05, 0.7);
  io::PointCloud plane = sphere;
  for (size_t i = 0; i < plane.size(); ++i) plane.xyz[3 * i + 2] = 0.7f;  // flattened
  const auto a = ComputeVfh(sphere, {}, "sphere");
  const auto b = ComputeVfh(plane, {}, "plane");
  ASSERT_EQ(a.size(), static_cast<size_t>(kVfhSize));
  double diff = 0, sum = 0;
  for (int i = 0; i < kVfhSize; ++i) {
    EXPECT_TRUE(std::isfinite(a[i]));
    EXPECT_GE(a[i], 0);
    sum += a[i];
    diff += std::abs(a[i] - b[i]);
  }
  EXPECT_GT(sum, 0);
  EXPECT_GT(diff, 0.2 * sum);
  io::PointCloud few = sphere;
  std::fill(few.label.begin(), few.label.end(), 0u);
  few.label[100] = 1;
  EXPECT_THROW(ComputeVfh(few, {}, "few"), DataError);
}

}  // namespace object_channels_test
}  // namespace hsm::perception
