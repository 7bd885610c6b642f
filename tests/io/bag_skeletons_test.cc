// Skeleton tracks from transform topics (io/bag_skeletons.h): the rules on transforms alone
// (openni_tracker's frames undone exactly, optical frames, users, partial frames, prefixes, other
// frames ignored, order by stamp, errors), then bags written with rosbag itself (tf2_msgs and the
// older tf/tfMessage, a labels CSV, a bag without transforms).
#include "hsm/io/bag_skeletons.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/bag_writer.h"
#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::io {
namespace {

using geometry::Joint;
using geometry::JointName;
using geometry::kJointCount;
using hsm::testing::BagWriter;
using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;

// NITE's coordinates (mm) of joint j of user u in frame k: distinct per joint, user and frame.
Eigen::Vector3d Nite(int j, int u, int k) {
  return {-300.0 + 40 * j + 500 * u, 900.0 - 100 * j + k, 2500.0 + 10 * j + 7 * k};
}

// What openni_tracker publishes for a NITE position: (Z, -X, Y) / 1000 in the camera's body frame.
BagTransform OpenniJoint(int j, int u, int k, double stamp,
                         const std::string& parent = "openni_depth_frame",
                         const std::string& prefix = "") {
  const Eigen::Vector3d p = Nite(j, u, k);
  BagTransform t;
  t.stamp = stamp;
  t.parent = parent;
  t.child = prefix + std::string(JointName(static_cast<Joint>(j))) + "_" + std::to_string(u);
  t.translation = {p.z() / 1000, -p.x() / 1000, p.y() / 1000};
  return t;
}

// The frames of `users`, one transform per joint per message as openni_tracker sends them, the
// joints of a frame 0.1 ms apart.
void AddFrames(TransformSkeletons* s, const std::vector<int>& users, int frames, double t0 = 100) {
  for (int k = 0; k < frames; ++k)
    for (int u : users)
      for (int j = 0; j < kJointCount; ++j)
        s->Add(OpenniJoint(j, u, k, t0 + k / 30.0 + 1e-4 * j), "/tf", 0);
}

void ExpectNite(const geometry::SkeletonSequence& seq, int u, int k_first = 0) {
  for (size_t i = 0; i < seq.frames.size(); ++i)
    for (int j = 0; j < kJointCount; ++j) {
      const Eigen::Vector3d want = Nite(j, u, k_first + static_cast<int>(i));
      EXPECT_LT((seq.frames[i].position_mm[j] - want).norm(), 1e-9)
          << "frame " << i << " joint " << j;
      EXPECT_EQ(seq.frames[i].confidence[j], 1.0f);
    }
}

TEST(BagSkeletons, UndoesOpenniTrackersChangeOfFrameExactly) {
  TransformSkeletons s("/data/rec.bag");
  AddFrames(&s, {1}, 3);
  const auto seqs = s.Finish(nullptr);
  ASSERT_EQ(seqs.size(), 1u);
  EXPECT_EQ(seqs[0].id, "rec_user1");
  EXPECT_EQ(seqs[0].source, "/data/rec.bag");
  EXPECT_EQ(seqs[0].person, "");
  ASSERT_EQ(seqs[0].frames.size(), 3u);
  ExpectNite(seqs[0], 1);
  EXPECT_DOUBLE_EQ(seqs[0].t0_s, 100);  // the frame's first joint (head)
  EXPECT_NEAR(seqs[0].time_s[2], 2 / 30.0, 1e-9);
  EXPECT_EQ(seqs[0].frame_number, (std::vector<long>{0, 1, 2}));
  EXPECT_EQ(seqs[0].up_hint, Eigen::Vector3d(0, 1, 0));
}

TEST(BagSkeletons, AnOpticalParentFrameHasYDown) {
  TransformSkeletons s("rec.bag");
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Vector3d p = Nite(j, 2, 0);
    BagTransform t;
    t.stamp = 5;
    t.parent = "camera_depth_optical_frame";
    t.child = std::string(JointName(static_cast<Joint>(j))) + "_2";
    t.translation = {p.x() / 1000, -p.y() / 1000, p.z() / 1000};
    s.Add(t, "/tf", 0);
  }
  const auto seqs = s.Finish(nullptr);
  ASSERT_EQ(seqs.size(), 1u);
  ExpectNite(seqs[0], 2);
}

TEST(BagSkeletons, OneTrackPerUserInOrderOfFirstAppearance) {
  TransformSkeletons s("rec.bag");
  AddFrames(&s, {3, 1}, 4);
  SkeletonReadStats stats;
  const auto seqs = s.Finish(&stats);
  ASSERT_EQ(seqs.size(), 2u);
  EXPECT_EQ(seqs[0].id, "rec_user3");
  EXPECT_EQ(seqs[1].id, "rec_user1");
  ExpectNite(seqs[0], 3);
  ExpectNite(seqs[1], 1);
  EXPECT_EQ(stats.frames_read, 8);
  EXPECT_EQ(stats.frames_dropped, 0);
  EXPECT_TRUE(stats.warnings.empty());
}

TEST(BagSkeletons, APartialFrameIsDroppedCountedAndNamed) {
  TransformSkeletons s("rec.bag");
  // The recording starts in the middle of a frame: its last 5 joints only.
  for (int j = 10; j < kJointCount; ++j) s.Add(OpenniJoint(j, 1, 0, 99), "/tf", 0);
  AddFrames(&s, {1}, 2);
  // And ends in the middle of one: its head only.
  s.Add(OpenniJoint(0, 1, 9, 200), "/tf", 77);
  SkeletonReadStats stats;
  const auto seqs = s.Finish(&stats);
  ASSERT_EQ(seqs.size(), 1u);
  ASSERT_EQ(seqs[0].frames.size(), 2u);
  ExpectNite(seqs[0], 1);
  EXPECT_EQ(stats.frames_dropped, 2);
  ASSERT_EQ(stats.warnings.size(), 1u);
  EXPECT_NE(stats.warnings[0].find("2 partial skeleton frames dropped"), std::string::npos)
      << stats.warnings[0];
  EXPECT_NE(stats.warnings[0].find("topic /tf message 0)"), std::string::npos) << stats.warnings[0];
}

TEST(BagSkeletons, PrefixesAreAllowedAndOtherFramesIgnored) {
  TransformSkeletons s("rec.bag");
  BagTransform robot;
  robot.parent = "map";
  for (const char* c : {"base_link", "head_camera", "head_1x", "left_hand_", "hand_1", "elbow_2"}) {
    robot.child = c;
    EXPECT_FALSE(s.Add(robot, "/tf", 0)) << c;
  }
  for (int j = 0; j < kJointCount; ++j)
    EXPECT_TRUE(s.Add(
        OpenniJoint(j, 4, 0, 1, "openni_depth_frame", j % 2 ? "/tracker/" : "tracker/"), "/tf", 0));
  const auto seqs = s.Finish(nullptr);
  ASSERT_EQ(seqs.size(), 1u);
  EXPECT_EQ(seqs[0].id, "rec_tracker_user4");
  ExpectNite(seqs[0], 4);
}

TEST(BagSkeletons, FramesAreOrderedByStamp) {
  TransformSkeletons s("rec.bag");
  for (int k : {1, 0, 2})
    for (int j = 0; j < kJointCount; ++j) s.Add(OpenniJoint(j, 1, k, 10 + k), "/tf", 0);
  const auto seqs = s.Finish(nullptr);
  ASSERT_EQ(seqs[0].frames.size(), 3u);
  ExpectNite(seqs[0], 1);
  EXPECT_EQ(seqs[0].frame_number, (std::vector<long>{1, 0, 2}));  // the bag's order
  EXPECT_EQ(seqs[0].time_s, (std::vector<double>{0, 1, 2}));
}

TEST(BagSkeletons, BadTransformsAreNamed) {
  {
    TransformSkeletons s("rec.bag");
    s.Add(OpenniJoint(0, 1, 0, 1), "/tf", 0);
    EXPECT_TRUE(ThrowsWith<DataError>(
        [&] { s.Add(OpenniJoint(1, 1, 0, 1, "camera_link"), "/tf", 1); },
        {"topic /tf message 1", "user 1", "'camera_link'", "'openni_depth_frame'"}));
  }
  {
    TransformSkeletons s("rec.bag");
    BagTransform t = OpenniJoint(0, 1, 0, 1);
    t.translation[1] = std::nan("");
    EXPECT_TRUE(
        ThrowsWith<DataError>([&] { s.Add(t, "/tf", 3); }, {"message 3", "head_1", "non-finite"}));
  }
  {
    TransformSkeletons s("rec.bag");
    BagTransform robot;
    robot.child = "base_link";
    s.Add(robot, "/tf", 0);
    EXPECT_TRUE(ThrowsWith<DataError>([&] { s.Finish(nullptr); },
                                      {"rec.bag", "no skeleton joint frames", "seen: base_link"}));
  }
  {
    TransformSkeletons s("rec.bag");
    for (int j = 0; j < 14; ++j) s.Add(OpenniJoint(j, 1, 0, 1), "/tf", 0);
    EXPECT_TRUE(ThrowsWith<DataError>([&] { s.Finish(nullptr); },
                                      {"rec.bag", "no whole frame: 1 frames lack a joint"}));
  }
  {
    // Joint stamps spread over more than half the frame period split every frame.
    TransformSkeletons s("rec.bag");
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < kJointCount; ++j)
        s.Add(OpenniJoint(j, 1, k, 10 + k / 30.0 + 0.003 * j), "/tf", k);
    EXPECT_TRUE(ThrowsWith<DataError>(
        [&] { s.Finish(nullptr); },
        {"no whole frame", "by a stamp more than half the frame period", "frame period 0.033"}));
  }
  {
    TransformSkeletons s("rec.bag");
    EXPECT_TRUE(ThrowsWith<DataError>([&] { s.Add(OpenniJoint(0, 1, 0, 0), "/tf", 4); },
                                      {"message 4", "head_1", "stamp 0", "unset"}));
  }
}

TEST(BagSkeletons, TwoTrackersWithPrefixesAreTwoSetsOfTracks) {
  TransformSkeletons s("rec.bag");
  for (int k = 0; k < 2; ++k)
    for (const std::string prefix : {"cam1/", "/cam2/"})
      for (int j = 0; j < kJointCount; ++j)
        s.Add(OpenniJoint(j, 1, k, 10 + k / 30.0, prefix + "openni_depth_frame", prefix), "/tf", k);
  const auto seqs = s.Finish(nullptr);
  ASSERT_EQ(seqs.size(), 2u);
  EXPECT_EQ(seqs[0].id, "rec_cam1_user1");
  EXPECT_EQ(seqs[1].id, "rec_cam2_user1");
  ExpectNite(seqs[0], 1);
  ExpectNite(seqs[1], 1);
}

TEST(BagSkeletons, AFrameSentTwiceIsKeptOnceAndAGapEndsASequence) {
  TransformSkeletons s("rec.bag");
  AddFrames(&s, {1}, 3);
  AddFrames(&s, {1}, 3);       // the same frames again (a second topic, or a relay)
  AddFrames(&s, {1}, 3, 105);  // 5 s later: tracking was lost and found again
  SkeletonReadStats stats;
  const auto seqs = s.Finish(&stats);
  ASSERT_EQ(seqs.size(), 2u);
  EXPECT_EQ(seqs[0].id, "rec_user1");
  EXPECT_EQ(seqs[1].id, "rec_user1_part2");
  ASSERT_EQ(seqs[0].frames.size(), 3u);
  ASSERT_EQ(seqs[1].frames.size(), 3u);
  ExpectNite(seqs[0], 1);
  ExpectNite(seqs[1], 1);
  EXPECT_DOUBLE_EQ(seqs[1].t0_s, 105);
  EXPECT_EQ(stats.frames_read, 6);
  EXPECT_EQ(stats.frames_dropped, 3);
  ASSERT_EQ(stats.warnings.size(), 1u);
  EXPECT_NE(stats.warnings[0].find("3 skeleton frames sent again with the same stamp"),
            std::string::npos)
      << stats.warnings[0];
}

// A bag as openni_tracker records it: one message per joint on /tf, with a robot frame between.
void WriteOpenniBag(const std::string& path, const std::vector<int>& users, int frames,
                    bool tf1_type = false) {
  BagWriter w(path);
  w.Transforms("/tf", 99, {{99, "map", "base_link", 1, 2, 3}}, tf1_type);
  for (int k = 0; k < frames; ++k)
    for (int u : users)
      for (int j = 0; j < kJointCount; ++j) {
        const double stamp = 100 + k / 30.0 + 1e-4 * j;
        const BagTransform t = OpenniJoint(j, u, k, stamp);
        w.Transforms(
            "/tf", stamp,
            {{stamp, t.parent, t.child, t.translation[0], t.translation[1], t.translation[2]}},
            tf1_type);
      }
  w.Close();
}

TEST(BagSkeletons, ReadsABagsTrackerTransformsAsASkeletonFormat) {
  TempDir tmp;
  for (bool tf1 : {false, true}) {
    const std::string bag = tmp.path() + (tf1 ? "/tf1.bag" : "/tf2.bag");
    WriteOpenniBag(bag, {1, 2}, 3, tf1);
    SkeletonReadStats stats;
    const auto seqs = ReadSkeletonFile(bag, ParseSkeletonFormat("rosbag"), {}, &stats);
    ASSERT_EQ(seqs.size(), 2u) << bag;
    EXPECT_EQ(seqs[0].id, tf1 ? "tf1_user1" : "tf2_user1");
    ExpectNite(seqs[0], 1);
    ExpectNite(seqs[1], 2);
    EXPECT_EQ(stats.frames_read, 6);
  }
}

TEST(BagSkeletons, AFolderOfBagsWithALabelsCsv) {
  TempDir tmp;
  std::filesystem::create_directories(tmp.path() + "/day1");
  WriteOpenniBag(tmp.path() + "/day1/desk.bag", {1}, 2);
  WriteOpenniBag(tmp.path() + "/sofa.bag", {1, 5}, 2);
  std::ofstream(tmp.path() + "/labels.csv")
      << "file,person,activity\nday1/desk.bag,s01,work\nsofa.bag,s02,relax\n";
  const SkeletonDataset ds =
      LoadSkeletonDataset(tmp.path(), SkeletonFormat::kRosbag, tmp.path() + "/labels.csv");
  ASSERT_EQ(ds.sequences.size(), 3u);
  EXPECT_EQ(ds.sequences[0].id, "desk_user1");
  EXPECT_EQ(ds.sequences[0].activity, "work");
  EXPECT_EQ(ds.sequences[2].id, "sofa_user5");
  EXPECT_EQ(ds.sequences[2].person, "s02");
  EXPECT_EQ(ds.sequences[2].activity, "relax");
}

TEST(BagSkeletons, ABagWithoutTransformsListsItsTopics) {
  TempDir tmp;
  const std::string bag = tmp.path() + "/cam.bag";
  {
    BagWriter w(bag);
    w.CameraInfo("/cam/camera_info", 1, 8, 6, 7, 7, 3.5, 2.5);
  }
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { ReadSkeletonFile(bag, SkeletonFormat::kRosbag); },
      {"cam.bag", "no transform topic", "/cam/camera_info (sensor_msgs/CameraInfo"}));
  EXPECT_TRUE(ThrowsWith<UsageError>([&] { ParseSkeletonFormat("bag"); }, {"hsm, rosbag"}));
}

}  // namespace
}  // namespace hsm::io
