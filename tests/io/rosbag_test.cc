// ROS 1 bags as RGB-D sequences: bags written with rosbag itself (tests/common/bag_writer.h),
// read back through libhsm_rosbag.so. Depth encodings 16UC1 (mm) and 32FC1 (m), colour
// encodings, camera info present, missing (the config's camera, a warning) and named but absent,
// stamps out of order, association as a folder's, and every bad input named: a truncated bag, a
// missing topic, a topic of the wrong type, an unknown encoding, big-endian depth, a repeated or
// zero stamp, no focal length.
#include "hsm/io/rosbag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "common/bag_writer.h"
#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/io/rgbd_sequence.h"

namespace hsm::io {
namespace {

using hsm::testing::BagWriter;
using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;

constexpr int kBagW = 8, kBagH = 6;
const char* const kDepthTopic = "/cam/depth/image";
const char* const kRgbTopic = "/cam/rgb/image";
const char* const kInfoTopic = "/cam/depth/camera_info";

// Depth of frame k in millimetres: 1000 + 10 x + 100 k, none in the first row.
cv::Mat BagDepthMm(int k) {
  cv::Mat d(kBagH, kBagW, CV_16UC1);
  for (int y = 0; y < kBagH; ++y)
    for (int x = 0; x < kBagW; ++x)
      d.at<uint16_t>(y, x) = y == 0 ? 0 : static_cast<uint16_t>(1000 + 10 * x + 100 * k);
  return d;
}

// Colour of frame k as R, G, B = (x * 20, y * 30, k * 40).
cv::Mat BagRgb(int k) {
  cv::Mat c(kBagH, kBagW, CV_8UC3);
  for (int y = 0; y < kBagH; ++y)
    for (int x = 0; x < kBagW; ++x) c.at<cv::Vec3b>(y, x) = cv::Vec3b(x * 20, y * 30, k * 40);
  return c;
}

CameraConfig BagConfig() {
  CameraConfig c;
  c.width = kBagW;
  c.height = kBagH;
  c.fx = c.fy = 7;
  c.cx = 3.5;
  c.cy = 2.5;
  c.height_m = 1.2;
  return c;
}

// n frames at 10 Hz from t = 100 s, depth 16UC1, colour rgb8 1 ms after the depth, and one
// camera info (unless not).
std::string WriteBag(const TempDir& tmp, int n = 3, bool camera_info = true,
                     const std::string& name = "a.bag") {
  const std::string path = tmp.File(name);
  BagWriter w(path);
  if (camera_info) w.CameraInfo(kInfoTopic, 100, kBagW, kBagH, 6.5, 6.25, 3.75, 2.75);
  for (int k = 0; k < n; ++k) {
    w.Image(kDepthTopic, 100 + 0.1 * k, "16UC1", BagDepthMm(k));
    w.Image(kRgbTopic, 100 + 0.1 * k + 0.001, "rgb8", BagRgb(k));
  }
  w.Close();
  return path;
}

RgbdBagTopics BagTopics() { return {kDepthTopic, kRgbTopic, ""}; }

TEST(RosBag, ListsTopicsWithTypesAndCounts) {
  TempDir tmp;
  const auto bag = RosBag::Open(WriteBag(tmp));
  ASSERT_EQ(bag->topics().size(), 3u);
  const BagTopic* d = bag->Find(kDepthTopic);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->type, "sensor_msgs/Image");
  EXPECT_EQ(d->messages, 3);
  EXPECT_EQ(bag->Find(kInfoTopic)->type, "sensor_msgs/CameraInfo");
  EXPECT_EQ(bag->Find("/nothing"), nullptr);
  EXPECT_NE(bag->TopicList().find("/cam/rgb/image (sensor_msgs/Image, 3 messages)"),
            std::string::npos)
      << bag->TopicList();
  EXPECT_DOUBLE_EQ(bag->Stamp(*d, 2), 100.2);
}

TEST(RosBag, Depth16InMillimetresRgb8AndCameraInfo) {
  TempDir tmp;
  const RgbdSequence seq = OpenRgbdBag(WriteBag(tmp), BagTopics(), CameraConfig());
  EXPECT_TRUE(seq.warnings.empty());
  EXPECT_EQ(seq.camera.fx, 6.5);  // K[0], K[4], K[2], K[5] of the sibling camera_info
  EXPECT_EQ(seq.camera.fy, 6.25);
  EXPECT_EQ(seq.camera.cx, 3.75);
  EXPECT_EQ(seq.camera.cy, 2.75);
  EXPECT_EQ(seq.camera.width, kBagW);
  EXPECT_EQ(seq.camera.height, kBagH);
  EXPECT_EQ(seq.camera.height_m, 1.0);  // the pose is the config's
  ASSERT_EQ(seq.frames.size(), 3u);
  EXPECT_DOUBLE_EQ(seq.frames[1].t_rgb, 100.101);
  EXPECT_DOUBLE_EQ(seq.frames[1].t_depth, 100.1);
  const RgbdImages im = LoadRgbdFrame(seq, 1);
  ASSERT_EQ(im.depth_m.type(), CV_32FC1);
  ASSERT_EQ(im.rgb.type(), CV_8UC3);
  EXPECT_FLOAT_EQ(im.depth_m.at<float>(2, 3), 1.130f);  // 1000 + 30 + 100 mm
  EXPECT_EQ(im.depth_m.at<float>(0, 3), 0.f);
  EXPECT_EQ(im.valid_depth, kBagW * (kBagH - 1));
  EXPECT_EQ(im.rgb.at<cv::Vec3b>(2, 3), cv::Vec3b(40, 60, 60));  // BGR of R 60, G 60, B 40
}

TEST(RosBag, Depth32FInMetresWithNanInfAndZeroAsNoDepthAndBgr8) {
  TempDir tmp;
  const std::string path = tmp.File("f.bag");
  {
    BagWriter w(path);
    cv::Mat d(kBagH, kBagW, CV_32FC1, cv::Scalar(2.5f));
    d.at<float>(1, 1) = std::numeric_limits<float>::quiet_NaN();
    d.at<float>(1, 2) = std::numeric_limits<float>::infinity();
    d.at<float>(1, 3) = 0;
    d.at<float>(1, 4) = -1;
    d.at<float>(2, 2) = 0.123456f;
    cv::Mat bgr(kBagH, kBagW, CV_8UC3, cv::Scalar(1, 2, 3));
    w.Image(kDepthTopic, 5, "32FC1", d);
    w.Image(kRgbTopic, 5, "bgr8", bgr);
  }
  const RgbdSequence seq = OpenRgbdBag(path, BagTopics(), BagConfig());
  const RgbdImages im = LoadRgbdFrame(seq, 0);
  for (int x = 1; x <= 4; ++x) EXPECT_EQ(im.depth_m.at<float>(1, x), 0.f) << x;
  EXPECT_EQ(im.depth_m.at<float>(2, 2), 0.123456f);
  EXPECT_EQ(im.depth_m.at<float>(3, 3), 2.5f);
  EXPECT_EQ(im.valid_depth, kBagW * kBagH - 4);
  EXPECT_EQ(im.rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(1, 2, 3));
}

TEST(RosBag, ColourEncodings) {
  TempDir tmp;
  const std::string path = tmp.File("c.bag");
  const cv::Vec3b rgb(200, 100, 50);  // R, G, B
  {
    BagWriter w(path);
    const cv::Mat rgba(kBagH, kBagW, CV_8UC4, cv::Scalar(200, 100, 50, 255));
    const cv::Mat bgra(kBagH, kBagW, CV_8UC4, cv::Scalar(50, 100, 200, 7));
    const cv::Mat mono(kBagH, kBagW, CV_8UC1, cv::Scalar(77));
    w.Image(kRgbTopic, 1, "rgba8", rgba);
    w.Image(kRgbTopic, 2, "bgra8", bgra);
    w.Image(kRgbTopic, 3, "mono8", mono);
    // is_bigendian says nothing about 8-bit samples.
    w.Image(kRgbTopic, 4, "rgb8", BagRgb(1), -1, /*big_endian=*/true);
    for (int k = 1; k <= 4; ++k) w.Image(kDepthTopic, k, "16UC1", BagDepthMm(0));
  }
  const RgbdSequence seq = OpenRgbdBag(path, BagTopics(), BagConfig());
  ASSERT_EQ(seq.frames.size(), 4u);
  EXPECT_EQ(LoadRgbdFrame(seq, 0).rgb.at<cv::Vec3b>(1, 1), cv::Vec3b(rgb[2], rgb[1], rgb[0]));
  EXPECT_EQ(LoadRgbdFrame(seq, 1).rgb.at<cv::Vec3b>(1, 1), cv::Vec3b(rgb[2], rgb[1], rgb[0]));
  EXPECT_EQ(LoadRgbdFrame(seq, 2).rgb.at<cv::Vec3b>(1, 1), cv::Vec3b(77, 77, 77));
  EXPECT_EQ(LoadRgbdFrame(seq, 3).rgb.at<cv::Vec3b>(2, 3), cv::Vec3b(40, 60, 60));
}

TEST(RosBag, NoCameraInfoTakesTheConfigsCameraWithAWarning) {
  TempDir tmp;
  const RgbdSequence seq =
      OpenRgbdBag(WriteBag(tmp, 2, /*camera_info=*/false), BagTopics(), BagConfig());
  ASSERT_EQ(seq.warnings.size(), 1u);
  EXPECT_NE(seq.warnings[0].find("no camera info topic /cam/depth/camera_info"), std::string::npos)
      << seq.warnings[0];
  EXPECT_NE(seq.warnings[0].find("config's camera: values (fx 7"), std::string::npos)
      << seq.warnings[0];
  EXPECT_EQ(seq.camera.fx, 7);
  EXPECT_EQ(seq.camera.height_m, 1.2);
  EXPECT_EQ(LoadRgbdFrame(seq, 1).valid_depth, kBagW * (kBagH - 1));
  // "none" ignores a camera info topic that is there.
  RgbdBagTopics none = BagTopics();
  none.camera_info = "none";
  const RgbdSequence s2 = OpenRgbdBag(WriteBag(tmp, 2, true, "b.bag"), none, BagConfig());
  EXPECT_EQ(s2.camera.fx, 7);
  ASSERT_EQ(s2.warnings.size(), 1u);
  // A camera info topic named explicitly must be there.
  RgbdBagTopics named = BagTopics();
  named.camera_info = "/cam/rgb/camera_info";
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { OpenRgbdBag(tmp.File("b.bag"), named, BagConfig()); },
                            {"b.bag", "no topic /cam/rgb/camera_info (camera info topic)",
                             "/cam/depth/camera_info (sensor_msgs/CameraInfo, 1 message)"}));
  // Without the config's right size the frames are refused, naming the size.
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { LoadRgbdFrame(OpenRgbdBag(tmp.File("a.bag"), BagTopics(), CameraConfig()), 0); },
      {"a.bag: frame 0", "topic /cam/rgb/image message 0", "images are 8x6",
       "the camera says 640x480"}));
}

TEST(RosBag, SiblingCameraInfoTopic) {
  EXPECT_EQ(SiblingCameraInfoTopic("/camera/depth/image_raw"), "/camera/depth/camera_info");
  EXPECT_EQ(SiblingCameraInfoTopic("/depth"), "/camera_info");
  EXPECT_EQ(SiblingCameraInfoTopic("depth"), "camera_info");
}

TEST(RosBag, StampsOutOfOrderAreTakenInStampOrder) {
  TempDir tmp;
  const std::string path = tmp.File("o.bag");
  const int order[] = {2, 0, 3, 1};  // recorded in this order, each message stamped 100 + k
  {
    BagWriter w(path);
    for (int j = 0; j < 4; ++j) {
      const int k = order[j];
      w.Image(kDepthTopic, 100 + k, "16UC1", BagDepthMm(k), 200 + j);
      w.Image(kRgbTopic, 100 + k, "rgb8", BagRgb(k), 200 + j);
    }
  }
  const RgbdSequence seq = OpenRgbdBag(path, BagTopics(), BagConfig());
  ASSERT_EQ(seq.frames.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(seq.frames[k].t_rgb, 100 + k);
    const RgbdImages im = LoadRgbdFrame(seq, k);  // frame k's content is message k's
    EXPECT_EQ(im.rgb.at<cv::Vec3b>(0, 0)[0], k * 40) << k;
    EXPECT_FLOAT_EQ(im.depth_m.at<float>(1, 0), 1 + 0.1f * k) << k;
  }
  ASSERT_EQ(seq.warnings.size(), 3u);  // no camera info, and each topic out of order
  EXPECT_NE(seq.warnings[1].find("topic /cam/rgb/image: 2 message(s) recorded out of "
                                 "header-stamp order, taken in stamp order"),
            std::string::npos)
      << seq.warnings[1];
}

TEST(RosBag, AssociatesAsAFoldersListsDo) {
  // The same stamps as rgb.txt / depth.txt and as a bag's topics: the same pairs.
  const std::vector<double> rgb = {10.000, 10.033, 10.066, 10.100, 10.500};
  const std::vector<double> depth = {10.010, 10.030, 10.071, 10.090, 10.300};
  TempDir tmp;
  std::string rl, dl;
  const std::string path = tmp.File("s.bag");
  {
    BagWriter w(path);
    for (double t : rgb) {
      w.Image(kRgbTopic, t, "rgb8", BagRgb(0));
      rl += std::to_string(t) + " rgb/x.png\n";
    }
    for (double t : depth) {
      w.Image(kDepthTopic, t, "16UC1", BagDepthMm(0));
      dl += std::to_string(t) + " depth/x.png\n";
    }
  }
  std::filesystem::create_directories(tmp.File("seq"));
  tmp.Write("seq/rgb.txt", rl);
  tmp.Write("seq/depth.txt", dl);
  const RgbdSequence folder = OpenRgbdSequence(tmp.File("seq"), BagConfig());
  const RgbdSequence bag = OpenRgbdBag(path, BagTopics(), BagConfig());
  ASSERT_EQ(bag.frames.size(), folder.frames.size());
  EXPECT_EQ(bag.frames.size(), 4u);
  for (size_t i = 0; i < bag.frames.size(); ++i) {
    EXPECT_NEAR(bag.frames[i].t_rgb, folder.frames[i].t_rgb, 1e-6) << i;
    EXPECT_NEAR(bag.frames[i].t_depth, folder.frames[i].t_depth, 1e-6) << i;
  }
  EXPECT_EQ(bag.rgb_unmatched, folder.rgb_unmatched);
  EXPECT_EQ(bag.depth_unmatched, folder.depth_unmatched);
}

TEST(RosBag, TruncatedBagIsADataErrorNamingTheFile) {
  TempDir tmp;
  const std::string path = WriteBag(tmp, 4);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { OpenRgbdBag(path, BagTopics(), BagConfig()); },
                                    {path, "not a readable ROS 1 bag"}));
  // Not a bag at all; no file.
  const std::string text = tmp.Write("t.bag", "hello\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { RosBag::Open(text); }, {text, "not a readable"}));
  EXPECT_TRUE(
      ThrowsWith<IoError>([&] { RosBag::Open(tmp.File("none.bag")); }, {"none.bag: no such file"}));
}

TEST(RosBag, AnIndexThatCrashesRosbagIsADataErrorNotACrash) {
  // An index entry whose offset points far beyond its chunk: rosbag 1.15 reads out of bounds
  // (SIGSEGV). The entry is the last copy of depth message 1's time (100 s, 1e8 ns) in the file,
  // in the index data records after the chunk; the offset follows it.
  TempDir tmp;
  const std::string path = WriteBag(tmp, 4);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const uint32_t when[2] = {100, 100000000};
  const size_t at = bytes.rfind(std::string(reinterpret_cast<const char*>(when), 8));
  ASSERT_NE(at, std::string::npos);
  bytes[at + 11] = static_cast<char>(0xbc);
  tmp.Write("a.bag", bytes);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { OpenRgbdBag(path, BagTopics(), BagConfig()); },
                                    {path, "rosbag crashed reading it (signal 11"}));
}

TEST(RosBag, MissingTopicListsTheBagsTopics) {
  TempDir tmp;
  RgbdBagTopics t = BagTopics();
  t.depth = "/camera/depth_registered/image_raw";
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { OpenRgbdBag(WriteBag(tmp), t, BagConfig()); },
      {"a.bag: no topic /camera/depth_registered/image_raw (depth topic); the bag has",
       "/cam/depth/image (sensor_msgs/Image, 3 messages)",
       "/cam/depth/camera_info (sensor_msgs/CameraInfo, 1 message)"}));
}

TEST(RosBag, WrongTypeOnATopic) {
  TempDir tmp;
  const std::string path = WriteBag(tmp);
  RgbdBagTopics t = BagTopics();
  t.depth = kInfoTopic;
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { OpenRgbdBag(path, t, BagConfig()); },
      {"topic /cam/depth/camera_info (depth topic) is sensor_msgs/CameraInfo, expected "
       "sensor_msgs/Image"}));
  t = BagTopics();
  t.camera_info = kRgbTopic;
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { OpenRgbdBag(path, t, BagConfig()); },
      {"topic /cam/rgb/image (camera info topic) is sensor_msgs/Image, expected "
       "sensor_msgs/CameraInfo"}));
}

TEST(RosBag, BadImagesAreNamedWithTopicAndMessageIndex) {
  TempDir tmp;
  const std::string path = tmp.File("e.bag");
  {
    BagWriter w(path);
    const cv::Mat yuv(kBagH, kBagW, CV_8UC2, cv::Scalar(1, 2));
    w.Image(kRgbTopic, 1, "rgb8", BagRgb(0));
    w.Image(kRgbTopic, 2, "yuv422", yuv);
    w.Image(kRgbTopic, 3, "rgb8", BagRgb(0));
    w.Image(kRgbTopic, 4, "rgb8", BagRgb(0));
    w.Image(kDepthTopic, 1, "16UC1", BagDepthMm(0));
    w.Image(kDepthTopic, 2, "16UC1", BagDepthMm(0));
    w.Image(kDepthTopic, 3, "16UC1", BagDepthMm(0), -1, /*big_endian=*/true);
    w.Image(kDepthTopic, 4, "8UC1", cv::Mat(kBagH, kBagW, CV_8UC1, cv::Scalar(3)));
  }
  const RgbdSequence seq = OpenRgbdBag(path, BagTopics(), BagConfig());
  EXPECT_EQ(LoadRgbdFrame(seq, 0).valid_depth, kBagW * (kBagH - 1));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { LoadRgbdFrame(seq, 1); },
      {"e.bag: topic /cam/rgb/image message 1: colour encoding 'yuv422' (expected rgb8"}));
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LoadRgbdFrame(seq, 2); },
                            {"topic /cam/depth/image message 2: a big-endian 16UC1 image"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { LoadRgbdFrame(seq, 3); },
      {"topic /cam/depth/image message 3: depth encoding '8UC1' (expected 16UC1"}));
  // --skip-bad's scan skips and counts them.
  const FrameScan scan = ForEachRgbdFrame(seq, true, [](size_t, const RgbdImages&) {});
  EXPECT_EQ(scan.loaded, 1);
  EXPECT_EQ(scan.skipped, 3);
}

TEST(RosBag, RepeatedOrZeroStampsAndNoFocalLength) {
  TempDir tmp;
  const std::string rep = tmp.File("r.bag");
  {
    BagWriter w(rep);
    w.Image(kRgbTopic, 1, "rgb8", BagRgb(0));
    w.Image(kRgbTopic, 1, "rgb8", BagRgb(1));
    w.Image(kDepthTopic, 1, "16UC1", BagDepthMm(0));
  }
  EXPECT_TRUE(ThrowsWith<DataError>([&] { OpenRgbdBag(rep, BagTopics(), BagConfig()); },
                                    {"r.bag: topic /cam/rgb/image message 1: header stamp 1 "
                                     "repeats message 0"}));
  const std::string zero = tmp.File("z.bag");
  {
    BagWriter w(zero);
    w.Image(kRgbTopic, 0, "rgb8", BagRgb(0), 5);
    w.Image(kDepthTopic, 1, "16UC1", BagDepthMm(0));
  }
  EXPECT_TRUE(ThrowsWith<DataError>([&] { OpenRgbdBag(zero, BagTopics(), BagConfig()); },
                                    {"z.bag: topic /cam/rgb/image message 0: header stamp 0"}));
  const std::string unc = tmp.File("u.bag");
  {
    BagWriter w(unc);
    w.CameraInfo(kInfoTopic, 1, kBagW, kBagH, 0, 0, 0, 0);
    w.Image(kRgbTopic, 1, "rgb8", BagRgb(0));
    w.Image(kDepthTopic, 1, "16UC1", BagDepthMm(0));
  }
  EXPECT_TRUE(ThrowsWith<DataError>([&] { OpenRgbdBag(unc, BagTopics(), BagConfig()); },
                                    {"u.bag: topic /cam/depth/camera_info message 0: no focal "
                                     "length",
                                     "--camera-info-topic none"}));
}

}  // namespace
}  // namespace hsm::io
