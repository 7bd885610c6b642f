// HOG features of detected people (perception/hog_features.h) on rendered frames, and the view
// segments of Fig. 4-5.
// (Among the sim tests: the frames come from sim's renderer, a module above perception.)
#include "hsm/perception/hog_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "hsm/core/error.h"
#include "hsm/sim/rgbd_render.h"

namespace hsm::perception {
namespace {

// A person at the origin, 1.65 m, arms down or (raised) hands above the head.
sim::JointsWorld Person(bool raised) {
  using geometry::Joint;
  sim::JointsWorld q;
  auto set = [&](Joint j, double x, double y, double z) {
    q[static_cast<int>(j)] = Eigen::Vector3d(x, y, z);
  };
  set(Joint::kHead, 0, 0, 1.65);
  set(Joint::kNeck, 0, 0, 1.45);
  set(Joint::kTorso, 0, 0, 1.15);
  set(Joint::kLeftShoulder, 0, 0.2, 1.42);
  set(Joint::kRightShoulder, 0, -0.2, 1.42);
  set(Joint::kLeftElbow, 0, 0.3, raised ? 1.65 : 1.15);
  set(Joint::kRightElbow, 0, -0.3, raised ? 1.65 : 1.15);
  set(Joint::kLeftHand, 0, 0.3, raised ? 1.9 : 0.9);
  set(Joint::kRightHand, 0, -0.3, raised ? 1.9 : 0.9);
  set(Joint::kLeftHip, 0, 0.1, 0.92);
  set(Joint::kRightHip, 0, -0.1, 0.92);
  set(Joint::kLeftKnee, 0, 0.1, 0.5);
  set(Joint::kRightKnee, 0, -0.1, 0.5);
  set(Joint::kLeftFoot, 0, 0.1, 0.08);
  set(Joint::kRightFoot, 0, -0.1, 0.08);
  return q;
}

struct Frame {
  sim::RenderedFrame r;
  cv::Mat bgr;
  HumanDetection det;
};

Frame Render(bool raised, double view_deg = 0) {
  io::CameraConfig cam;
  cam.height_m = 1.3;
  const double a = view_deg * M_PI / 180;
  Frame f;
  f.r = sim::RenderFrame(cam, sim::LookAt({1.5 * std::cos(a), 1.5 * std::sin(a), 1.3}, {0, 0, 1.3}),
                         {Person(raised)}, sim::BodyShape{}, sim::DefaultOfficeScene(),
                         sim::DepthSensor{}, 5, 0);
  cv::cvtColor(f.r.intensity, f.bgr, cv::COLOR_GRAY2BGR);
  HumanDetectionOptions o;
  o.scan_top_m = 2.0;  // raised hands reach 1.95 m
  const auto d = DetectHumans(f.r.depth_m, f.bgr, cam, o);
  EXPECT_EQ(d.size(), 1u);
  if (!d.empty()) f.det = d[0];
  return f;
}

double Distance(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

TEST(HogFeatures, DimensionsCropsAndChannels) {
  const HogExtractor both;
  EXPECT_EQ(both.dim(), 2 * 756);  // 64 x 128, 16 px cells: 3 x 7 blocks of 4 cells x 9 bins
  HogOptions d;
  d.channels = "depth";
  EXPECT_EQ(HogExtractor(d).dim(), 756);
  const Frame f = Render(false);
  std::vector<float> x;
  both.Compute(f.r.depth_m, f.bgr, f.det, &x);
  ASSERT_EQ(static_cast<int>(x.size()), both.dim());
  for (float v : x) ASSERT_TRUE(std::isfinite(v) && v >= 0);
  // The depth crop: the body's relief around 128, background 0, at the window's size.
  const cv::Mat crop = both.DepthCrop(f.r.depth_m, f.det);
  EXPECT_EQ(crop.size(), cv::Size(64, 128));
  EXPECT_EQ(crop.at<uint8_t>(0, 0), 0);
  const int body = cv::countNonZero(crop);
  EXPECT_GT(body, 0.15 * crop.total());
  EXPECT_LT(body, 0.7 * crop.total());
  EXPECT_NEAR(crop.at<uint8_t>(64, 32), 128, 40);  // the torso, near the median depth
  // Depth-only features need no colour image; intensity ones do.
  std::vector<float> xd;
  HogExtractor(d).Compute(f.r.depth_m, cv::Mat(), f.det, &xd);
  EXPECT_EQ(std::vector<float>(x.begin(), x.begin() + 756), xd);
  EXPECT_THROW(both.Compute(f.r.depth_m, cv::Mat(), f.det, &x), DataError);
  EXPECT_THROW(both.Compute(f.r.depth_m, cv::Mat(10, 10, CV_8UC3), f.det, &x), DataError);
  HumanDetection off = f.det;
  off.box = cv::Rect(2000, 2000, 10, 10);
  EXPECT_THROW(both.Compute(f.r.depth_m, f.bgr, off, &x), DataError);
}

TEST(HogFeatures, PostureChangesTheFeaturesMoreThanSensorNoise) {
  const HogExtractor hog;
  const Frame down = Render(false), up = Render(true);
  // The same pose again with other noise (another seed) is near; raised arms are far.
  io::CameraConfig cam;
  cam.height_m = 1.3;
  Frame again = down;
  again.r =
      sim::RenderFrame(cam, sim::LookAt({1.5, 0, 1.3}, {0, 0, 1.3}), {Person(false)},
                       sim::BodyShape{}, sim::DefaultOfficeScene(), sim::DepthSensor{}, 99, 0);
  std::vector<float> a, b, c;
  hog.Compute(down.r.depth_m, down.bgr, down.det, &a);
  hog.Compute(again.r.depth_m, down.bgr, down.det, &b);
  hog.Compute(up.r.depth_m, up.bgr, up.det, &c);
  EXPECT_LT(Distance(a, b), 0.5 * Distance(a, c));
}

TEST(HogFeatures, TheDetectorMeasuresTheBodysShape) {
  const Frame down = Render(false), up = Render(true);
  // The seed slice is the body's top: the head (about 1.65 m up, the top of its sphere) or the
  // raised hands above it; about a shoulder's width across the line of sight (the camera looks
  // along x), and the reach of the arms from the body's centre.
  EXPECT_NEAR(down.det.head_height_m, 1.7, 0.1);
  EXPECT_GT(up.det.head_height_m, down.det.head_height_m + 0.15);
  EXPECT_GT(down.det.width_m, 0.35);
  EXPECT_LT(down.det.width_m, 0.8);
  EXPECT_GT(down.det.reach_m, 0.15);
  EXPECT_LT(down.det.reach_m, 0.6);
}

TEST(HogFeatures, ViewSegmentsAndOptions) {
  EXPECT_EQ(ViewSegment(0), 0);
  EXPECT_EQ(ViewSegment(22.4), 0);
  EXPECT_EQ(ViewSegment(22.6), 1);
  EXPECT_EQ(ViewSegment(90), 2);
  EXPECT_EQ(ViewSegment(180), 4);
  EXPECT_EQ(ViewSegment(350), 0);
  EXPECT_EQ(ViewSegment(-30), 7);
  EXPECT_EQ(ViewSegment(720 + 45), 1);
  EXPECT_EQ(ViewSegment(100, 1), 0);
  HogOptions o;
  o.window_w = 60;  // not a multiple of 16
  EXPECT_THROW(o.Check(), ConfigError);
  o = {};
  o.channels = "colour";
  EXPECT_THROW(o.Check(), ConfigError);
  EXPECT_EQ(HogOptions::FromJson(HogOptions{}.ToJson()).ToJson(), HogOptions{}.ToJson());
  EXPECT_THROW(HogOptions::FromJson(Json{{"window_w", 64}}), DataError);
}

}  // namespace
}  // namespace hsm::perception
