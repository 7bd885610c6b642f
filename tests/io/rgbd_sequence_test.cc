// TUM RGB-D sequences: writing, reading back, association and every bad input named.
#include "hsm/io/rgbd_sequence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/io/image.h"

namespace hsm::io {
namespace {

using hsm::testing::TempDir;

CameraConfig Small() {
  CameraConfig c;
  c.width = 32;
  c.height = 24;
  c.cx = 15.5;
  c.cy = 11.5;
  c.fx = c.fy = 30;
  return c;
}

// Depth 0.5 m + 0.01 m per column, no depth in the first row; colour encodes (x, y, t).
void Frame(int k, const CameraConfig& c, cv::Mat* bgr, cv::Mat* depth) {
  *bgr = cv::Mat(c.height, c.width, CV_8UC3);
  *depth = cv::Mat(c.height, c.width, CV_32FC1);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      bgr->at<cv::Vec3b>(y, x) = cv::Vec3b(x * 7, y * 9, k * 30);
      depth->at<float>(y, x) = y == 0 ? 0.f : 0.5f + 0.01f * x + 0.1f * k;
    }
}

std::string Written(const TempDir& tmp, int n = 5) {
  const std::string dir = tmp.File("seq");
  RgbdSequenceWriter w(dir, Small());
  for (int k = 0; k < n; ++k) {
    cv::Mat bgr, depth;
    Frame(k, Small(), &bgr, &depth);
    w.Write(100.0 + k / 30.0, bgr, depth);
  }
  w.Close();
  return dir;
}

template <typename E>
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RgbdSequence, WrittenSequenceReadsBackWithinTheDepthQuantum) {
  TempDir tmp;
  const std::string dir = Written(tmp);
  const CameraConfig cam = CameraConfigOfSequence(dir);
  EXPECT_EQ(cam.width, 32);
  EXPECT_EQ(cam.fx, 30);
  const RgbdSequence seq = OpenRgbdSequence(dir, cam);
  ASSERT_EQ(seq.frames.size(), 5u);
  EXPECT_EQ(seq.rgb_unmatched, 0);
  EXPECT_EQ(seq.depth_unmatched, 0);
  for (size_t k = 0; k < 5; ++k) {
    const RgbdImages img = LoadRgbdFrame(seq, k);
    cv::Mat bgr, depth;
    Frame(static_cast<int>(k), Small(), &bgr, &depth);
    EXPECT_EQ(cv::norm(img.rgb, bgr, cv::NORM_INF), 0.0);
    EXPECT_EQ(img.valid_depth, 32 * 23);
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 32; ++x)
        ASSERT_NEAR(img.depth_m.at<float>(y, x), depth.at<float>(y, x), 0.5 / 5000 + 1e-6);
  }
}

TEST(RgbdSequence, AssociationIsGreedyByTimeDifferenceWithinTheWindow) {
  TempDir tmp;
  const std::string dir = Written(tmp, 1);  // images to point at
  const std::string img = "rgb/100.000000.png", dep = "depth/100.000000.png";
  tmp.Write("seq/rgb.txt", "# color\n0.000 " + img + "\n0.033 " + img + "\n0.066 " + img +
                               "\n0.100 " + img + "\n");
  // 0.030 is nearer to 0.033 than to 0.000 (0.003 vs 0.030 > window); 0.040 then pairs with
  // nothing (0.033 is taken, 0.066 is 0.026 away); 0.090 -> 0.100; 0.5 matches nothing.
  tmp.Write("seq/depth.txt",
            "0.030 " + dep + "\n0.040 " + dep + "\n0.090 " + dep + "\n0.5 " + dep + "\n");
  const RgbdSequence seq = OpenRgbdSequence(dir, Small());
  ASSERT_EQ(seq.frames.size(), 2u);
  EXPECT_DOUBLE_EQ(seq.frames[0].t_rgb, 0.033);
  EXPECT_DOUBLE_EQ(seq.frames[0].t_depth, 0.030);
  EXPECT_DOUBLE_EQ(seq.frames[1].t_rgb, 0.100);
  EXPECT_DOUBLE_EQ(seq.frames[1].t_depth, 0.090);
  EXPECT_EQ(seq.rgb_listed, 4);
  EXPECT_EQ(seq.rgb_unmatched, 2);
  EXPECT_EQ(seq.depth_unmatched, 2);
  // A wider window (0.05 s) takes one more pair: 0.066 with 0.040 (0.090 went to 0.100, which
  // is nearer); 0.000 stays alone, both its candidates being taken by nearer frames.
  CameraConfig wide = Small();
  wide.max_difference_s = 0.05;
  const RgbdSequence w = OpenRgbdSequence(dir, wide);
  ASSERT_EQ(w.frames.size(), 3u);
  EXPECT_DOUBLE_EQ(w.frames[1].t_rgb, 0.066);
  EXPECT_DOUBLE_EQ(w.frames[1].t_depth, 0.040);
}

TEST(RgbdSequence, BadListsAreErrorsNamingFileAndLine) {
  TempDir tmp;
  const std::string dir = Written(tmp, 2);
  auto with_rgb = [&](const std::string& text) {
    tmp.Write("seq/rgb.txt", text);
    return ErrorOf<DataError>([&] { OpenRgbdSequence(dir, Small()); });
  };
  EXPECT_NE(with_rgb("# c\n100.0 rgb/100.000000.png extra\n").find("rgb.txt:2"), std::string::npos);
  EXPECT_NE(with_rgb("abc rgb/100.000000.png\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(with_rgb("nan rgb/100.000000.png\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(with_rgb("100.0\n").find("timestamp filename"), std::string::npos);
  EXPECT_NE(with_rgb("100.0 /abs/x.png\n").find("relative"), std::string::npos);
  EXPECT_NE(with_rgb("100.0 rgb/a.png\n100.0 rgb/b.png\n").find("repeats line 1"),
            std::string::npos);
  EXPECT_NE(with_rgb("5.0 rgb/100.000000.png\n").find("no rgb / depth pair"), std::string::npos);
  std::remove((dir + "/depth.txt").c_str());
  EXPECT_NE(ErrorOf<IoError>([&] { OpenRgbdSequence(dir, Small()); }).find("depth.txt"),
            std::string::npos);
}

TEST(RgbdSequence, BadFramesNameTheFrameOrAreSkippedAndCounted) {
  TempDir tmp;
  const std::string dir = Written(tmp, 5);
  const RgbdSequence seq = OpenRgbdSequence(dir, Small());
  // Frame 1: 8-bit depth. Frame 2: missing rgb. Frame 3: depth of another size. Frame 4: no
  // valid depth.
  hsm::io::WritePng(dir + "/" + seq.frames[1].depth_path, cv::Mat(24, 32, CV_8UC1, cv::Scalar(50)));
  std::remove((dir + "/" + seq.frames[2].rgb_path).c_str());
  hsm::io::WritePng(dir + "/" + seq.frames[3].depth_path,
                    cv::Mat(12, 16, CV_16UC1, cv::Scalar(900)));
  hsm::io::WritePng(dir + "/" + seq.frames[4].depth_path, cv::Mat(24, 32, CV_16UC1, cv::Scalar(0)));
  auto err = [&](size_t i) { return ErrorOf<DataError>([&] { LoadRgbdFrame(seq, i); }); };
  EXPECT_NO_THROW(LoadRgbdFrame(seq, 0));
  EXPECT_NE(err(1).find("frame 1 (t 100.033333)"), std::string::npos) << err(1);
  EXPECT_NE(err(1).find("16-bit"), std::string::npos) << err(1);
  EXPECT_NE(err(1).find("got 8-bit"), std::string::npos) << err(1);
  EXPECT_NE(err(2).find("frame 2"), std::string::npos) << err(2);
  EXPECT_NE(err(2).find("no such file"), std::string::npos) << err(2);
  EXPECT_NE(err(3).find("rgb is 32x24, depth 16x12"), std::string::npos) << err(3);
  EXPECT_NE(err(4).find("no valid depth"), std::string::npos) << err(4);
  // Without --skip-bad the first bad frame stops the scan; with it, four are counted.
  int seen = 0;
  EXPECT_THROW(ForEachRgbdFrame(seq, false, [&](size_t, const RgbdImages&) { ++seen; }), DataError);
  EXPECT_EQ(seen, 1);
  seen = 0;
  const FrameScan scan = ForEachRgbdFrame(seq, true, [&](size_t, const RgbdImages&) { ++seen; });
  EXPECT_EQ(seen, 1);
  EXPECT_EQ(scan.loaded, 1);
  EXPECT_EQ(scan.skipped, 4);
  ASSERT_EQ(scan.skipped_reasons.size(), 4u);
  // Images of another size than the camera's.
  CameraConfig other = Small();
  other.width = 64;
  const RgbdSequence wrong = OpenRgbdSequence(dir, other);
  EXPECT_NE(ErrorOf<DataError>([&] { LoadRgbdFrame(wrong, 0); }).find("camera config says 64x24"),
            std::string::npos);
}

TEST(RgbdSequence, CameraConfigErrorsNameTheKey) {
  CameraConfig c;
  c.fx = 0;
  EXPECT_NE(ErrorOf<ConfigError>([&] { c.Check(); }).find("camera.fx"), std::string::npos);
  c = CameraConfig{};
  c.depth_scale = -1;
  EXPECT_NE(ErrorOf<ConfigError>([&] { c.Check(); }).find("camera.depth_scale"), std::string::npos);
  c = CameraConfig{};
  c.pitch_deg = 95;
  EXPECT_NE(ErrorOf<ConfigError>([&] { c.Check(); }).find("camera.pitch_deg"), std::string::npos);
  TempDir tmp;
  tmp.Write("camera.yaml", "camera:\n  fx: 500\n  focal: 3\n");
  EXPECT_NE(ErrorOf<ConfigError>([&] { CameraConfigOfSequence(tmp.path()); }).find("focal"),
            std::string::npos);
  tmp.Write("camera.yaml", "camera:\n  fy: 0\n");
  EXPECT_NE(ErrorOf<ConfigError>([&] { CameraConfigOfSequence(tmp.path()); }).find("camera.fy"),
            std::string::npos);
  // Without camera.yaml the fallback is used.
  TempDir empty;
  EXPECT_EQ(CameraConfigOfSequence(empty.path(), Small()).width, 32);
  // From a config section.
  const Config cfg = Config::Parse("camera: {fx: 570.3, depth_scale: 1000}\n", "test");
  CameraConfig r;
  ReadCameraConfig(cfg.Child("camera"), &r);
  cfg.Finish();
  EXPECT_DOUBLE_EQ(r.fx, 570.3);
  EXPECT_DOUBLE_EQ(r.depth_scale, 1000);
}

TEST(RgbdSequence, DepthEncodingRoundsClampsAndMarksMissing) {
  cv::Mat d(1, 5, CV_32FC1);
  d.at<float>(0, 0) = 1.0f;
  d.at<float>(0, 1) = 1.00011f;  // 5000.55 -> 5001
  d.at<float>(0, 2) = 20.0f;     // beyond 13.1 m -> 65535
  d.at<float>(0, 3) = std::numeric_limits<float>::quiet_NaN();
  d.at<float>(0, 4) = -2.0f;
  const cv::Mat e = EncodeDepth(d, 5000);
  ASSERT_EQ(e.type(), CV_16UC1);
  EXPECT_EQ(e.at<uint16_t>(0, 0), 5000);
  EXPECT_EQ(e.at<uint16_t>(0, 1), 5001);
  EXPECT_EQ(e.at<uint16_t>(0, 2), 65535);
  EXPECT_EQ(e.at<uint16_t>(0, 3), 0);
  EXPECT_EQ(e.at<uint16_t>(0, 4), 0);
}

TEST(RgbdSequence, WriterRefusesTimeGoingBackAndWrongSizes) {
  TempDir tmp;
  RgbdSequenceWriter w(tmp.File("s"), Small());
  cv::Mat bgr, depth;
  Frame(0, Small(), &bgr, &depth);
  w.Write(10.0, bgr, depth);
  EXPECT_THROW(w.Write(10.0, bgr, depth), DataError);
  EXPECT_THROW(w.Write(10.0000004, bgr, depth), DataError);  // the same file name
  EXPECT_THROW(w.Write(9.5, bgr, depth), DataError);         // "9.500000" > "10.000000" as text
  EXPECT_THROW(w.Write(0.5, bgr, depth), DataError);
  EXPECT_THROW(w.Write(2.0, cv::Mat(10, 10, CV_8UC3), cv::Mat(10, 10, CV_32FC1)), DataError);
  EXPECT_EQ(w.frames(), 1);
  // Nothing is listed before Close().
  EXPECT_FALSE(std::ifstream(tmp.File("s/rgb.txt")).good());
  w.Close();
  EXPECT_TRUE(std::ifstream(tmp.File("s/rgb.txt")).good());
  EXPECT_THROW(w.Write(30.0, bgr, depth), DataError);
}

}  // namespace
}  // namespace hsm::io
