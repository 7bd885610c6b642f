// The RGB-D renderer: exact geometry without noise, the sensor's faults, determinism, and the
// placement of real skeletons on the floor.
#include "hsm/sim/rgbd_render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "hsm/io/skeleton_reader.h"

namespace hsm::sim {
namespace {

io::CameraConfig Cam(int w = 160, int h = 120) {
  io::CameraConfig c;
  c.width = w;
  c.height = h;
  c.fx = c.fy = 131.25;  // 525 / 4
  c.cx = (w - 1) / 2.0;
  c.cy = (h - 1) / 2.0;
  return c;
}

// Every joint at p: the body is a set of concentric spheres, the largest the torso's.
JointsWorld Point(const Eigen::Vector3d& p) {
  JointsWorld q;
  q.fill(p);
  return q;
}

DepthSensor Exact() {
  DepthSensor s;
  s.noise = false;
  return s;
}

TEST(RgbdRender, SphereDepthMaskAndEdgesWithoutNoise) {
  const io::CameraConfig cam = Cam(161, 121);  // a pixel exactly on the optical axis
  const Eigen::Vector3d p(2.0, 0, 1.0);
  const Eigen::Isometry3d pose = LookAt({0, 0, 1.0}, p);
  OfficeScene empty;
  empty.floor = false;
  const BodyShape shape;
  const RenderedFrame f = RenderFrame(cam, pose, {Point(p)}, shape, empty, Exact(), 1, 0);
  EXPECT_NEAR(f.depth_m.at<float>(60, 80), 2.0 - shape.torso, 1e-5);
  EXPECT_EQ(f.mask.at<uint8_t>(60, 80), 1);
  EXPECT_EQ(f.mask.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(f.depth_m.at<float>(0, 0), 0.0f);  // nothing there
  // The sphere's image is a disc of radius f r / sqrt(d^2 - r^2) pixels.
  const double r_px = cam.fx * shape.torso / std::sqrt(4.0 - shape.torso * shape.torso);
  EXPECT_NEAR(f.person_pixels[0], M_PI * r_px * r_px, 0.08 * M_PI * r_px * r_px);
  EXPECT_EQ(cv::countNonZero(f.mask), f.person_pixels[0]);
  // The rim borders the empty background: no depth there, as a Kinect at depth edges.
  const int rim = 80 + static_cast<int>(std::floor(r_px));
  EXPECT_EQ(f.mask.at<uint8_t>(60, rim), 1);
  EXPECT_EQ(f.depth_m.at<float>(60, rim), 0.0f);
  EXPECT_GT(f.depth_m.at<float>(60, rim - 3), 0.0f);
  // Joints project to the centre.
  EXPECT_NEAR(f.joints_px[0][0].x(), 80, 1e-9);
  EXPECT_NEAR(f.joints_px[0][0].y(), 60, 1e-9);
  EXPECT_NEAR(f.joints_camera_m[0][0].z(), 2.0, 1e-12);
}

TEST(RgbdRender, ColourFaceHairClothesAndFurniture) {
  // A person 2 m in front of the camera facing it: the face is the person's skin tone, the
  // shirt its colour; turned away, the head is hair. Furniture has its colour, or the grey of
  // its albedo.
  const io::CameraConfig cam = Cam(161, 121);
  const JointsWorld front = StandingPose(0, 0, 1.65);  // faces +x
  const Eigen::Isometry3d pose = LookAt({2.0, 0, 1.4}, {0, 0, 1.4});
  OfficeScene room;
  room.floor = false;
  room.boxes = {{"wood", {-1.1, -2, 0}, {-1.0, 0, 2}, 0.5, {0.55, 0.38, 0.22}},
                {"grey", {-1.1, 0, 0}, {-1.0, 2, 2}, 0.5}};
  Appearance look;
  look.skin = SkinTone(5);
  look.hair = {0.06, 0.05, 0.05};
  look.shirt = {0.62, 0.14, 0.14};
  const std::vector<Appearance> looks = {look};
  auto colour_at = [&](const RenderedFrame& f, const Eigen::Vector3d& world) -> Eigen::Vector3d {
    const Eigen::Vector3d c = pose.inverse() * world;
    const int u = static_cast<int>(std::lround(cam.fx * c.x() / c.z() + cam.cx));
    const int v = static_cast<int>(std::lround(cam.fy * c.y() / c.z() + cam.cy));
    const cv::Vec3b bgr = f.bgr.at<cv::Vec3b>(v, u);
    return Eigen::Vector3d(bgr[2], bgr[1], bgr[0]) / 255.0;
  };
  auto hue_of = [](const Eigen::Vector3d& c) { return Eigen::Vector3d(c / c.maxCoeff()); };
  const RenderedFrame f = RenderFrame(cam, pose, {front}, BodyShape{}, room, Exact(), 1, 0, looks);
  ASSERT_EQ(f.bgr.type(), CV_8UC3);
  EXPECT_TRUE(hue_of(colour_at(f, front[0] + Eigen::Vector3d(0, 0, -0.02)))
                  .isApprox(hue_of(look.skin), 0.05));
  EXPECT_TRUE(
      hue_of(colour_at(f, front[2])).isApprox(hue_of(look.shirt), 0.05));  // the torso joint
  const RenderedFrame back =
      RenderFrame(cam, pose, {Turned(front, M_PI)}, BodyShape{}, room, Exact(), 1, 0, looks);
  EXPECT_LT(colour_at(back, front[0]).maxCoeff(), 0.07);  // black hair
  EXPECT_TRUE(hue_of(colour_at(f, {-1.0, -1.0, 0.3})).isApprox(hue_of({0.55, 0.38, 0.22}), 0.05));
  const Eigen::Vector3d grey = colour_at(f, {-1.0, 1.5, 0.3});
  EXPECT_NEAR(grey.x(), grey.z(), 1.5 / 255);
  // Turned keeps the hips' midpoint and the heights; the Monk scale has ten swatches, light to
  // dark; appearances are drawn deterministically.
  const JointsWorld side = Turned(front, M_PI / 2);
  const int lh = static_cast<int>(geometry::Joint::kLeftHip),
            rh = static_cast<int>(geometry::Joint::kRightHip);
  EXPECT_TRUE((side[lh] + side[rh]).isApprox(front[lh] + front[rh], 1e-9));
  EXPECT_FALSE(side[lh].isApprox(front[lh], 1e-3));
  for (int j = 0; j < geometry::kJointCount; ++j) EXPECT_NEAR(side[j].z(), front[j].z(), 1e-12);
  EXPECT_GT(SkinTone(0).sum(), SkinTone(9).sum());
  EXPECT_THROW(SkinTone(10), DataError);
  EXPECT_EQ(AppearanceFromSeed(7).shirt, AppearanceFromSeed(7).shirt);
  EXPECT_EQ(AppearanceFromSeed(7).skin, AppearanceFromSeed(7).skin);
}

TEST(RgbdRender, FloorDepthMatchesThePinholeModelAndRangeLimits) {
  const io::CameraConfig cam = Cam(160, 121);
  OfficeScene floor_only;
  const Eigen::Isometry3d pose = LookAt({0, 0, 1.0}, {1, 0, 1.0});  // level, 1 m up
  const RenderedFrame f = RenderFrame(cam, pose, {}, BodyShape{}, floor_only, Exact(), 1, 0);
  // Row v below the centre sees the floor at z = h fy / (v - cy).
  for (int v : {100, 105, 110}) {
    const double z = 1.0 * cam.fy / (v - cam.cy);
    EXPECT_NEAR(f.depth_m.at<float>(v, 40), z, 1e-4 * z) << v;
  }
  // Above the horizon nothing; just below it beyond max_range_m (5 m) nothing either.
  EXPECT_EQ(f.depth_m.at<float>(30, 40), 0.0f);
  EXPECT_EQ(f.depth_m.at<float>(61, 40), 0.0f);  // z = 131 m
  EXPECT_EQ(f.depth_m.at<float>(80, 40), 0.0f);  // z = 6.6 m
  EXPECT_GT(f.intensity.at<uint8_t>(100, 40), 0);
}

TEST(RgbdRender, NoiseIsKinectLikeAndDeterministicPerFrame) {
  const io::CameraConfig cam = Cam();
  OfficeScene wall;
  wall.floor = false;
  wall.boxes = {{"wall", {2.0, -5, -5}, {2.2, 5, 5}, 0.8}};
  const Eigen::Isometry3d pose = LookAt({0, 0, 1.0}, {1, 0, 1.0});
  const DepthSensor noisy;
  const RenderedFrame a = RenderFrame(cam, pose, {}, BodyShape{}, wall, noisy, 7, 3);
  const RenderedFrame b = RenderFrame(cam, pose, {}, BodyShape{}, wall, noisy, 7, 3);
  const RenderedFrame c = RenderFrame(cam, pose, {}, BodyShape{}, wall, noisy, 7, 4);
  EXPECT_EQ(cv::norm(a.depth_m, b.depth_m, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.depth_m, c.depth_m, cv::NORM_INF), 0.0);
  // Along the central row the wall is at z = 2 m; the error is quantised disparity noise:
  // sigma_z ~ z^2 sigma_d / (f b) plus the quantum z^2 step / (f b) / sqrt(12).
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int u = 20; u < 140; ++u)
    for (int v = 40; v < 80; ++v) {
      const double z = a.depth_m.at<float>(v, u);
      ASSERT_GT(z, 0);
      sum += z - 2.0;
      sum2 += (z - 2.0) * (z - 2.0);
      ++n;
    }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  const double fb = cam.fx * noisy.baseline_m;
  const double expect =
      4.0 / fb * std::hypot(noisy.disparity_sigma_px, noisy.disparity_step_px / std::sqrt(12.0));
  EXPECT_NEAR(mean, 0.0, 0.2 * expect);
  EXPECT_NEAR(sd, expect, 0.25 * expect);
  // Depth values come in the disparity quanta: fb / z is a multiple of 1/8 pixel.
  const double z = a.depth_m.at<float>(60, 80);
  const double q = fb / z / noisy.disparity_step_px;
  EXPECT_NEAR(q, std::round(q), 1e-3);
}

TEST(RgbdRender, RealSkeletonStandsOnTheFloorFacingTheHeading) {
  const char* env = std::getenv("HSM_DATA");
  const std::string data = env ? env : std::string(HSM_SOURCE_DIR) + "/../shared/data";
  const std::string dir = data + "/skeletons/florence";
  if (!std::ifstream(dir + "/README.md").good()) GTEST_SKIP() << "no " << dir;
  const io::SkeletonDataset ds = io::LoadSkeletonDataset(dir, io::SkeletonFormat::kFlorence);
  ASSERT_FALSE(ds.sequences.empty());
  const geometry::SkeletonSequence& s = ds.sequences.front();
  for (double heading : {0.0, 1.0, -2.5}) {
    const Placement p = PlaceOnFloor(s.frames[0], s.up_hint, {0.5, -0.25}, heading);
    const JointsWorld q = ToWorld(s.frames[0], p);
    using geometry::Joint;
    auto at = [&](Joint j) { return q[static_cast<int>(j)]; };
    EXPECT_NEAR(std::min(at(Joint::kLeftFoot).z(), at(Joint::kRightFoot).z()), 0.06, 1e-9);
    const Eigen::Vector3d hip = 0.5 * (at(Joint::kLeftHip) + at(Joint::kRightHip));
    EXPECT_NEAR(hip.x(), 0.5, 1e-9);
    EXPECT_NEAR(hip.y(), -0.25, 1e-9);
    EXPECT_GT(at(Joint::kHead).z(), hip.z() + 0.3);  // head above the hips
    Eigen::Vector3d left = at(Joint::kLeftHip) - at(Joint::kRightHip);
    left.z() = 0;
    const Eigen::Vector3d facing = left.cross(Eigen::Vector3d::UnitZ()).normalized();
    EXPECT_NEAR(facing.x(), std::cos(heading), 1e-9);
    EXPECT_NEAR(facing.y(), std::sin(heading), 1e-9);
  }
  // Rendered from 1.5 m in front at 1 m height, the person covers a good part of the image.
  const Placement p = PlaceOnFloor(s.frames[0], s.up_hint, {0, 0}, 0.0);
  const Eigen::Isometry3d pose = LookAt({1.5, 0, 1.0}, {0, 0, 0.9});
  const RenderedFrame f = RenderFrame(Cam(), pose, {ToWorld(s.frames[0], p)}, BodyShape{},
                                      DefaultOfficeScene(), DepthSensor{}, 1, 0);
  EXPECT_GT(f.person_pixels[0], 0.05 * 160 * 120);
  EXPECT_LT(f.person_pixels[0], 0.6 * 160 * 120);
}

TEST(RgbdRender, OptionsNameTheBadKey) {
  BodyShape b;
  b.thigh = 0;
  try {
    b.Check();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("render.body.thigh"), std::string::npos);
  }
  const Config c = Config::Parse("sensor: {max_range_m: 0.1}\n", "t");
  BodyShape body;
  DepthSensor sensor;
  try {
    ReadRenderOptions(c, &body, &sensor);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("render.sensor.max_range_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace hsm::sim
