// Depth human detection (thesis §4.1.2.2) on frames of the RGB-D renderer: two people among
// furniture, the depth cut, the scan range, the tracker's ids and speed (eq. 2.13), and the
// decimated scan (the default) against the thesis' full-resolution one.
// (Among the sim tests: the frames come from sim's renderer, a module above perception.)
#include "hsm/perception/depth_human_detection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/test_util.h"
#include "hsm/core/config.h"
#include "hsm/core/error.h"
#include "hsm/sim/rgbd_render.h"

namespace hsm::perception {
namespace {

// A person standing at (x, y) in world metres, arms down, `height` tall (head joint).
sim::JointsWorld Standing(double x, double y, double height = 1.65, double reach = 0) {
  return sim::StandingPose(x, y, height, reach);
}

struct Scene {
  io::CameraConfig cam;
  sim::RenderedFrame frame;
};

// Camera 1.3 m up at (1.6, 0) looking level along -x (at 1.4 m it sees heights 0.66-1.94 m);
// the floor frame's x is then -world x, y -world y.
Scene Render(const std::vector<sim::JointsWorld>& people, uint64_t frame = 0) {
  Scene s;
  s.cam.height_m = 1.3;
  sim::OfficeScene office = sim::DefaultOfficeScene();
  office.boxes.push_back({"chair_near", {0.1, 1.0, 0}, {0.6, 1.5, 0.46}, 0.35});
  office.boxes.push_back({"table_near", {-0.6, -1.6, 0}, {0.4, -1.0, 0.74}, 0.5});
  s.frame = sim::RenderFrame(s.cam, sim::LookAt({1.6, 0, 1.3}, {0, 0, 1.3}), people,
                             sim::BodyShape{}, office, sim::DepthSensor{}, 3, frame);
  return s;
}

cv::Rect MaskBox(const cv::Mat& mask, int id) {
  cv::Mat m = mask == id;
  return cv::boundingRect(m);
}

TEST(DepthHumanDetection, FindsTwoPeopleAmongFurnitureWithTheirHeadsAndPlaces) {
  const Scene s = Render({Standing(0.2, 0.45), Standing(0.4, -0.55, 1.55)});
  const std::vector<HumanDetection> d = DetectHumans(s.frame.depth_m, {}, s.cam, {});
  ASSERT_EQ(d.size(), 2u);
  // The taller one's head is found first; each box matches its person's rendered mask.
  for (size_t i = 0; i < 2; ++i) {
    const cv::Rect truth = MaskBox(s.frame.mask, static_cast<int>(i + 1));
    EXPECT_GE(BoxIou(d[i].box, truth), 0.8) << i << " " << d[i].box << " vs " << truth;
    cv::Mat both;
    cv::bitwise_and(d[i].mask, s.frame.mask == static_cast<int>(i + 1), both);
    EXPECT_GT(cv::countNonZero(both), 0.8 * d[i].points);
  }
  // Head heights: the top of a 0.10 m head sphere at 1.65 and 1.55 m, less the few points of the
  // very top that do not make a slice of 40.
  EXPECT_NEAR(d[0].head_height_m, 1.75, 0.04);
  EXPECT_NEAR(d[1].head_height_m, 1.65, 0.04);
  // Floor positions in the camera's floor frame: (1.6 - x, -y), within the body's thickness.
  EXPECT_NEAR(d[0].floor_xy.x(), 1.4, 0.15);
  EXPECT_NEAR(d[0].floor_xy.y(), -0.45, 0.08);
  EXPECT_NEAR(d[1].floor_xy.x(), 1.2, 0.15);
  EXPECT_NEAR(d[1].floor_xy.y(), 0.55, 0.08);
}

TEST(DepthHumanDetection, DepthCutAndScanRangeBoundWhatIsFound) {
  // The thesis' detector: beyond 2 m is background. The defaults look as far as the sensor.
  const HumanDetectionOptions thesis = HumanDetectionOptions::Thesis();
  const Scene far = Render({Standing(-1.0, 0.3)});  // 2.6 m from the camera
  EXPECT_TRUE(DetectHumans(far.frame.depth_m, {}, far.cam, thesis).empty());
  const auto found_far = DetectHumans(far.frame.depth_m, {}, far.cam, {});
  ASSERT_EQ(found_far.size(), 1u);
  EXPECT_GT(BoxIou(found_far[0].box, MaskBox(far.frame.mask, 1)), 0.9);
  // A 0.9 m "person" (a child, a coat stand) is below the scan.
  const Scene low = Render({Standing(0.3, 0.0, 0.85)});
  EXPECT_TRUE(DetectHumans(low.frame.depth_m, {}, low.cam, {}).empty());
  // Scanning down to 0.5 m finds it, and the near table (0.74 m) too: why the scan stops at 1 m.
  HumanDetectionOptions wide;
  wide.scan_bottom_m = 0.5;
  const auto found = DetectHumans(low.frame.depth_m, {}, low.cam, wide);
  bool person = false;
  for (const HumanDetection& d : found) person |= BoxIou(d.box, MaskBox(low.frame.mask, 1)) > 0.8;
  EXPECT_TRUE(person);
  EXPECT_EQ(found.size(), 2u);
  // Furniture alone is never a person.
  const Scene empty = Render({});
  EXPECT_TRUE(DetectHumans(empty.frame.depth_m, {}, empty.cam, {}).empty());
  // Options come from the config's detection section; bad ones name their key.
  HumanDetectionOptions read;
  ReadHumanDetectionOptions(
      Config::Parse("depth_cut_m: 2\nrange_scaled: false\nreference_range_m: 3\n"
                    "max_above_head_m: 0\nmax_head_width_m: 0.8\nmin_body_width_m: 0.3\n"
                    "exclude_flat: false\n",
                    "t.yaml"),
      &read);
  EXPECT_EQ(read.depth_cut_m, 2);
  EXPECT_FALSE(read.range_scaled);
  EXPECT_EQ(read.reference_range_m, 3);
  EXPECT_EQ(read.max_above_head_m, 0);
  EXPECT_EQ(read.max_head_width_m, 0.8);
  EXPECT_EQ(read.min_body_width_m, 0.3);
  EXPECT_FALSE(read.exclude_flat);
  EXPECT_TRUE(hsm::testing::ThrowsWith<ConfigError>(
      [] {
        HumanDetectionOptions o;
        ReadHumanDetectionOptions(Config::Parse("reference_range_m: 0\n", "t.yaml"), &o);
      },
      {"detection.reference_range_m"}));
  EXPECT_TRUE(hsm::testing::ThrowsWith<ConfigError>(
      [] {
        HumanDetectionOptions o;
        ReadHumanDetectionOptions(Config::Parse("max_head_width_m: -1\n", "t.yaml"), &o);
      },
      {"detection.max_head_width_m"}));
  EXPECT_TRUE(hsm::testing::ThrowsWith<ConfigError>(
      [] {
        HumanDetectionOptions o;
        ReadHumanDetectionOptions(Config::Parse("min_body_width_m: -0.1\n", "t.yaml"), &o);
      },
      {"detection.min_body_width_m"}));
  // Options and inputs are checked.
  HumanDetectionOptions bad;
  bad.scan_top_m = 0.9;
  EXPECT_THROW(bad.Check(), ConfigError);
  EXPECT_THROW(DetectHumans(cv::Mat(10, 10, CV_32FC1), {}, empty.cam, {}), DataError);
}

TEST(DepthHumanDetection, TracksKeepTheirIdsAndMeasureSpeed) {
  HumanTracker tracker;
  std::vector<int> ids_a, ids_b;
  for (int k = 0; k < 30; ++k) {
    const double t = k / 30.0;
    // A walks at 0.9 m/s along y, ending 0.7 m from B, who stands (nearer, their hands touch
    // and they are one connected body in depth).
    const Scene s = Render({Standing(0.2, -0.9 + 0.9 * t), Standing(0.3, 0.7, 1.55)}, k);
    const auto d = DetectHumans(s.frame.depth_m, {}, s.cam, {});
    ASSERT_EQ(d.size(), 2u) << k;
    const auto tr = tracker.Update(t, d);
    ids_a.push_back(tr[0].track);
    ids_b.push_back(tr[1].track);
    if (k == 29) {
      EXPECT_NEAR(tr[0].speed_m_s, 0.9, 0.25);
      EXPECT_LT(tr[1].speed_m_s, 0.25);
      EXPECT_NEAR(tracker.MeanSpeed(), (tr[0].speed_m_s + tr[1].speed_m_s) / 2, 1e-12);
    }
  }
  for (int id : ids_a) EXPECT_EQ(id, ids_a[0]);
  for (int id : ids_b) EXPECT_EQ(id, ids_b[0]);
  EXPECT_NE(ids_a[0], ids_b[0]);
  EXPECT_THROW(tracker.Update(0.5, {}), DataError);  // time going back
}

TEST(DepthHumanDetection, DecimatedScanFindsWhatTheFullResolutionScanFinds) {
  // decimate 2 (the default) scans a quarter of the pixels; the people, their boxes, masks and
  // heads are those of the thesis' full-resolution scan (decimate 1), within a few pixels.
  HumanDetectionOptions full;
  full.decimate = 1;
  HumanDetector detector;  // reused across frames and options
  for (uint64_t k = 0; k < 3; ++k) {
    const Scene s =
        Render({Standing(0.2, 0.45 - 0.1 * k), Standing(0.4, -0.55 + 0.1 * k, 1.55)}, k);
    detector.set_options({});
    const std::vector<HumanDetection> fast = detector.Detect(s.frame.depth_m, {}, s.cam);
    const std::vector<HumanDetection> slow = DetectHumans(s.frame.depth_m, {}, s.cam, full);
    ASSERT_EQ(fast.size(), 2u) << k;
    ASSERT_EQ(slow.size(), 2u) << k;
    for (size_t i = 0; i < 2; ++i) {
      EXPECT_GE(BoxIou(fast[i].box, slow[i].box), 0.97) << k << " " << i;
      EXPECT_NEAR(fast[i].points, slow[i].points, 0.02 * slow[i].points) << k << " " << i;
      EXPECT_EQ(cv::countNonZero(fast[i].mask), fast[i].points);
      cv::Mat both;
      cv::bitwise_and(fast[i].mask, slow[i].mask, both);
      EXPECT_GT(cv::countNonZero(both), 0.97 * slow[i].points) << k << " " << i;
      EXPECT_NEAR(fast[i].head_height_m, slow[i].head_height_m, 0.02) << k << " " << i;
      EXPECT_LT((fast[i].floor_xy - slow[i].floor_xy).norm(), 0.02) << k << " " << i;
    }
    // The detector's buffers carry nothing from frame to frame.
    const std::vector<HumanDetection> again = detector.Detect(s.frame.depth_m, {}, s.cam);
    ASSERT_EQ(again.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(again[i].box, fast[i].box);
      EXPECT_EQ(again[i].points, fast[i].points);
    }
  }
  HumanDetectionOptions bad;
  bad.decimate = 0;
  EXPECT_TRUE(testing::ThrowsWith<ConfigError>([&] { bad.Check(); }, {"detection.decimate"}));
  bad.decimate = 5;
  EXPECT_TRUE(
      testing::ThrowsWith<ConfigError>([&] { HumanDetector{bad}; }, {"detection.decimate"}));
}

}  // namespace
}  // namespace hsm::perception
