// hsm extract rgbd --bag end to end: a bag made (with rosbag itself) from a sequence rendered
// from real KARD skeleton motion gives the same detections and features as the folder, with
// 16UC1 (mm) and 32FC1 (m) depth; and the command's messages for a truncated bag, a missing
// topic, a wrong type and no camera info. And a bag's skeleton tracker transforms read by
// hsm extract skeleton --format rosbag.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/bag_writer.h"
#include "e2e/e2e_util.h"
#include "hsm/io/image.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/io/skeleton_reader.h"

namespace hsm::e2e {
namespace {

const std::string kBagKard = DataDir() + "/skeletons/kard";
constexpr double kBagShift = 1000;  // rendered frames start at t = 0; a ROS stamp 0 is "unset"

// One rendered view of two KARD people, 4 frames, depth PNGs in millimetres (depth_scale 1000,
// what ROS's 16UC1 holds), its lists shifted by kBagShift seconds into `seq`.
std::string RenderForBag(const TempDir& tmp) {
  const std::string cam = tmp.path() + "/cam.yaml";
  WriteFile(cam, "camera:\n  height_m: 1.3\n  depth_scale: 1000\n");
  const std::string out = tmp.path() + "/render";
  const RunResult r = RunHsm({"render",
                              "--skeletons",
                              kBagKard,
                              "--format",
                              "kard",
                              "--sequence",
                              "a06_s01_e01_realworld",
                              "--views",
                              "1",
                              "--max-frames",
                              "4",
                              "--stride",
                              "8",
                              "--people",
                              "2",
                              "--config",
                              cam,
                              "--out",
                              out,
                              "--quiet"},
                             tmp.path());
  EXPECT_EQ(r.exit_code, 0) << r;
  std::string dir;
  for (const auto& e : std::filesystem::recursive_directory_iterator(out))
    if (e.path().filename() == "rgb.txt") dir = e.path().parent_path().string();
  EXPECT_FALSE(dir.empty()) << "no rendered sequence in " << out;
  const std::string seq = tmp.path() + "/seq";
  std::filesystem::create_directories(seq);
  for (const char* sub : {"rgb", "depth"}) std::filesystem::copy(dir + "/" + sub, seq + "/" + sub);
  std::filesystem::copy_file(dir + "/camera.yaml", seq + "/camera.yaml");
  for (const char* list : {"rgb.txt", "depth.txt"}) {
    std::string shifted;
    for (const std::string& line : ReadLines(dir + "/" + list)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream f(line);
      double t = 0;
      std::string file;
      f >> t >> file;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6f ", t + kBagShift);
      shifted += buf + file + "\n";
    }
    WriteFile(seq + "/" + list, shifted);
  }
  return seq;
}

// The folder's frames as a bag: colour bgr8 on /kinect/rgb/image_color, depth 16UC1 (the PNG's
// millimetres) or 32FC1 (hsm's metres) on /kinect/depth/image_raw, and the camera's intrinsics
// on /kinect/depth/camera_info unless `camera_info` is false.
void FolderToBag(const std::string& seq_dir, const std::string& bag, bool depth32,
                 bool camera_info = true) {
  const io::CameraConfig cam = io::CameraConfigOfSequence(seq_dir);
  const io::RgbdSequence seq = io::OpenRgbdSequence(seq_dir, cam);
  hsm::testing::BagWriter w(bag);
  if (camera_info)
    w.CameraInfo("/kinect/depth/camera_info", seq.frames[0].t_depth, cam.width, cam.height, cam.fx,
                 cam.fy, cam.cx, cam.cy);
  for (size_t i = 0; i < seq.frames.size(); ++i) {
    const io::RgbdFrame& f = seq.frames[i];
    w.Image("/kinect/rgb/image_color", f.t_rgb, "bgr8", io::ReadPng(seq_dir + "/" + f.rgb_path));
    if (depth32)
      w.Image("/kinect/depth/image_raw", f.t_depth, "32FC1", io::LoadRgbdFrame(seq, i).depth_m);
    else
      w.Image("/kinect/depth/image_raw", f.t_depth, "16UC1",
              io::ReadPng(seq_dir + "/" + f.depth_path));
  }
}

std::vector<std::string> BagArgs(const std::string& bag) {
  return {"extract",       "rgbd",
          "--bag",         bag,
          "--depth-topic", "/kinect/depth/image_raw",
          "--rgb-topic",   "/kinect/rgb/image_color"};
}

RunResult RunBag(const std::string& bag, const std::vector<std::string>& more,
                 const std::string& scratch) {
  std::vector<std::string> args = BagArgs(bag);
  args.insert(args.end(), more.begin(), more.end());
  return RunHsm(args, scratch);
}

// detections.jsonl without each record's "sequence" (the folder or the bag), t to 1 us.
std::vector<Json> BagDetections(const std::string& out) {
  std::vector<Json> v;
  for (const std::string& line : ReadLines(out + "/detections.jsonl")) {
    Json j = Json::parse(line);
    j.erase("sequence");
    v.push_back(j);
  }
  return v;
}

// features.csv without its first column (the sequence).
std::vector<std::string> BagFeatures(const std::string& out) {
  std::vector<std::string> v;
  for (const std::string& line : ReadLines(out + "/features.csv"))
    v.push_back(line.substr(line.find(',')));
  return v;
}

TEST(BagExtractRgbd, ABagOfARenderedSequenceGivesTheFoldersDetections) {
  if (!Exists(kBagKard)) GTEST_SKIP() << kBagKard << " is not there";
  TempDir tmp;
  const std::string seq = RenderForBag(tmp);
  ASSERT_FALSE(HasFailure());
  // The folder's own camera as --config for both: the bag's pose above the floor comes from it,
  // its intrinsics from the bag's camera info.
  const std::string cfg = seq + "/camera.yaml";
  RunResult r =
      RunHsm({"extract", "rgbd", seq, "--config", cfg, "--out", tmp.path() + "/o_dir", "--quiet"},
             tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::vector<Json> want = BagDetections(tmp.path() + "/o_dir");
  ASSERT_EQ(want.size(), 4u);
  size_t people = 0;
  for (const Json& f : want) people += f["people"].size();
  EXPECT_GE(people, 4u);  // the two people are found (not an empty comparison)
  for (bool depth32 : {false, true}) {
    const std::string bag = tmp.path() + (depth32 ? "/f32.bag" : "/u16.bag");
    FolderToBag(seq, bag, depth32);
    const std::string out = tmp.path() + (depth32 ? "/o_f32" : "/o_u16");
    r = RunBag(bag, {"--config", cfg, "--out", out}, tmp.path());
    ASSERT_EQ(r.exit_code, 0) << r;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << r;
    const std::vector<Json> got = BagDetections(out);
    ASSERT_EQ(got.size(), want.size()) << depth32;
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_NEAR(got[i]["t"].get<double>(), want[i]["t"].get<double>(), 1e-6) << i;
      Json a = got[i], b = want[i];
      a.erase("t");
      b.erase("t");
      EXPECT_EQ(a, b) << (depth32 ? "32FC1" : "16UC1") << " frame " << i;
    }
    EXPECT_EQ(BagFeatures(out), BagFeatures(tmp.path() + "/o_dir")) << depth32;
    const Json s = ReadJson(out + "/summary.json");
    EXPECT_EQ(s["frames"].get<int>(), 4);
    EXPECT_EQ(s["sequences"][0]["sequence"], bag);
    EXPECT_EQ(s["sequences"][0]["camera"]["fx"].get<double>(),
              io::CameraConfigOfSequence(seq).fx);  // from the bag's camera info
  }
}

TEST(BagExtractRgbd, ErrorsAndWarningsOfTheCommand) {
  if (!Exists(kBagKard)) GTEST_SKIP() << kBagKard << " is not there";
  TempDir tmp;
  const std::string seq = RenderForBag(tmp);
  ASSERT_FALSE(HasFailure());
  const std::string cfg = seq + "/camera.yaml";
  // No camera info: the config's camera with a warning, and the same detections.
  const std::string nci = tmp.path() + "/nci.bag";
  FolderToBag(seq, nci, false, /*camera_info=*/false);
  RunResult r = RunBag(nci, {"--config", cfg, "--out", tmp.path() + "/o_nci"}, tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.err.find("no camera info topic /kinect/depth/camera_info: the intrinsics are the "
                       "config's camera: values"),
            std::string::npos)
      << r;
  EXPECT_EQ(ReadJson(tmp.path() + "/o_nci/summary.json")["frames"].get<int>(), 4);
  // A missing topic lists the bag's topics with their types.
  r = RunHsm({"extract", "rgbd", "--bag", nci, "--depth-topic", "/camera/depth/image",
              "--rgb-topic", "/kinect/rgb/image_color", "--out", tmp.path() + "/o_t"},
             tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r;
  for (const char* part : {"nci.bag: no topic /camera/depth/image (depth topic); the bag has ",
                           "/kinect/depth/image_raw (sensor_msgs/Image, 4 messages)",
                           "/kinect/rgb/image_color (sensor_msgs/Image, 4 messages)"})
    EXPECT_NE(r.err.find(part), std::string::npos) << part << "\n" << r;
  // A wrong type.
  const std::string good = tmp.path() + "/good.bag";
  FolderToBag(seq, good, false);
  r = RunHsm({"extract", "rgbd", "--bag", good, "--depth-topic", "/kinect/depth/camera_info",
              "--rgb-topic", "/kinect/rgb/image_color", "--out", tmp.path() + "/o_w"},
             tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("/kinect/depth/camera_info (depth topic) is sensor_msgs/CameraInfo, "
                       "expected sensor_msgs/Image"),
            std::string::npos)
      << r;
  // A truncated bag: a message naming the file, no crash.
  const std::string cut = tmp.path() + "/cut.bag";
  std::filesystem::copy_file(good, cut);
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) / 2);
  r = RunBag(cut, {"--out", tmp.path() + "/o_cut"}, tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find(cut + ": not a readable ROS 1 bag"), std::string::npos) << r;
  // A corrupt record header at the end (the last copy of the first frame's stamp, 1000 s 0 ns,
  // is in the chunk's info record): the reason, and none of rosbag's own log lines.
  std::string bytes = ReadFile(good);
  const uint32_t first[2] = {1000, 0};
  const size_t at = bytes.rfind(std::string(reinterpret_cast<const char*>(first), 8));
  ASSERT_NE(at, std::string::npos);
  bytes[at + 11] = static_cast<char>(0xbc);
  const std::string bad = tmp.path() + "/bad.bag";
  WriteFile(bad, bytes);
  r = RunBag(bad, {"--out", tmp.path() + "/o_bad"}, tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find(bad + ": not a readable ROS 1 bag (Error reading CHUNK_INFO"),
            std::string::npos)
      << r;
  EXPECT_EQ(r.err.find("TCPROS"), std::string::npos) << r;
  // Flags: --bag without its topics, topics without --bag, no input at all.
  r = RunHsm({"extract", "rgbd", "--bag", good, "--out", tmp.path() + "/o_f"}, tmp.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("--bag needs --depth-topic and --rgb-topic"), std::string::npos) << r;
  r = RunHsm({"extract", "rgbd", seq, "--depth-topic", "/d", "--out", tmp.path() + "/o_g"},
             tmp.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("need --bag"), std::string::npos) << r;
  r = RunHsm({"extract", "rgbd", "--out", tmp.path() + "/o_h"}, tmp.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("no input"), std::string::npos) << r;
}

// hsm extract skeleton --format rosbag: a real KARD recording put in a bag as openni_tracker
// publishes a NITE skeleton (one /tf message per joint, child <joint>_1 in openni_depth_frame,
// NITE's (X, Y, Z) mm as (Z, -X, Y) m, the joints of a frame 0.1 ms apart, stamps from 1000 s) and
// a robot frame between them gives the same features as the file, with the labels CSV's person
// and activity.
TEST(BagExtractSkeleton, AKardRecordingInAnOpenniTrackerBagGivesTheFilesFeatures) {
  const std::string file = kBagKard + "/a06_s01_e01_realworld.txt";
  if (!Exists(file)) GTEST_SKIP() << file << " is not there";
  TempDir tmp;
  const auto seqs = io::ReadSkeletonFile(file, io::SkeletonFormat::kKard);
  ASSERT_EQ(seqs.size(), 1u);
  const geometry::SkeletonSequence& seq = seqs[0];
  const std::string bag = tmp.path() + "/desk.bag";
  {
    hsm::testing::BagWriter w(bag);
    for (size_t i = 0; i < seq.frames.size(); ++i) {
      for (int j = 0; j < geometry::kJointCount; ++j) {
        const double stamp = kBagShift + seq.time_s[i] + 1e-4 * j;
        const Eigen::Vector3d& p = seq.frames[i].position_mm[j];
        const std::string child =
            std::string(geometry::JointName(static_cast<geometry::Joint>(j))) + "_1";
        w.Transforms(
            "/tf", stamp,
            {{stamp, "openni_depth_frame", child, p.z() / 1000, -p.x() / 1000, p.y() / 1000}});
      }
      if (i % 10 == 0) w.Transforms("/tf", kBagShift + seq.time_s[i], {{1, "map", "base_link"}});
    }
  }
  WriteFile(tmp.path() + "/labels.csv", "file,person,activity\ndesk.bag,s01,draw_x\n");
  RunResult r =
      RunHsm({"extract", "skeleton", file, "--format", "kard", "--out", tmp.path() + "/o_file"},
             tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  r = RunHsm({"extract", "skeleton", bag, "--format", "rosbag", "--labels",
              tmp.path() + "/labels.csv", "--out", tmp.path() + "/o_bag"},
             tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::vector<std::string> want = ReadLines(tmp.path() + "/o_file/features.csv");
  const std::vector<std::string> got = ReadLines(tmp.path() + "/o_bag/features.csv");
  ASSERT_EQ(got.size(), want.size());
  ASSERT_GT(got.size(), 100u);
  EXPECT_EQ(got[0], want[0]);
  auto split = [](const std::string& line) {
    std::vector<std::string> v;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) v.push_back(f);
    return v;
  };
  for (size_t i = 1; i < got.size(); ++i) {
    const std::vector<std::string> g = split(got[i]), w = split(want[i]);
    ASSERT_EQ(g.size(), w.size()) << got[i];
    EXPECT_EQ(g[0], "desk_user1");
    for (size_t c = 1; c < g.size(); ++c) {
      char* end = nullptr;
      const double a = std::strtod(g[c].c_str(), &end);
      if (end == g[c].c_str() || *end != '\0') {  // person, activity, posture
        EXPECT_EQ(g[c], w[c]) << "row " << i << " column " << c;
        continue;
      }
      // time_s is the bag's own time: the stamps, kBagShift on.
      const double b = std::strtod(w[c].c_str(), nullptr) + (c == 4 ? kBagShift : 0);
      EXPECT_NEAR(a, b, 1e-6 * std::max(1.0, std::abs(b))) << "row " << i << " column " << c;
    }
  }
  // A bag without skeleton frames says what it holds.
  const std::string empty = tmp.path() + "/robot.bag";
  {
    hsm::testing::BagWriter w(empty);
    w.Transforms("/tf", 1, {{1, "map", "base_link"}, {1, "base_link", "head_camera"}});
  }
  r = RunHsm({"extract", "skeleton", empty, "--format", "rosbag", "--out", tmp.path() + "/o_e"},
             tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("robot.bag: no skeleton joint frames in its transform topics"),
            std::string::npos)
      << r;
  EXPECT_NE(r.err.find("child frames seen: base_link, head_camera"), std::string::npos) << r;
}

}  // namespace
}  // namespace hsm::e2e
