// End-to-end tests of hsm extract objects: a small ascii cloud of a floor, a table and a box on
// it written here, the real mOSD and office clouds when present, and bad input.
#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "common/mesh_files.h"
#include "e2e/e2e_util.h"
#include "hsm/geometry/pose.h"
#include "hsm/io/mesh.h"
#include "hsm/io/pcd.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/sim/rgbd_render.h"

namespace hsm::e2e {
namespace objects_e2e {

class Objects : public HsmTest {
 protected:
  // An organised 160 x 120 ascii PCD (f = 131.25 px) of a camera 1.3 m above a floor, looking
  // 30 degrees down at a table top 0.75 m high with the top of a 0.4 x 0.4 x 0.15 m box on it,
  // labelled as mOSD's are: the table 1, the box 20, the floor 0.
  void WriteRoom(const std::string& name) const {
    const double th = M_PI / 6, f = 131.25, cx = 79.5, cy = 59.5;
    const double ux = 0, uy = -std::cos(th), uz = -std::sin(th);  // up in the camera frame
    const double fy = -std::sin(th), fz = std::cos(th);           // forward
    std::string pcd =
        "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 160\n"
        "HEIGHT 120\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 19200\nDATA ascii\n";
    for (int v = 0; v < 120; ++v)
      for (int u = 0; u < 160; ++u) {
        double dx = (u - cx) / f, dy = (v - cy) / f, dz = 1;
        const double n = std::sqrt(dx * dx + dy * dy + dz * dz);
        dx /= n, dy /= n, dz /= n;
        const double du = ux * dx + uy * dy + uz * dz;
        if (du >= -0.05) {
          pcd += "nan nan nan 0\n";
          continue;
        }
        double t = -1.3 / du;
        int label = 0;
        const double tt = -0.55 / du, ahead = tt * (fy * dy + fz * dz);
        if (ahead > 1.0 && ahead < 1.8 && std::abs(tt * dx) < 0.5) t = tt, label = 1;
        const double tb = -0.40 / du, box_ahead = tb * (fy * dy + fz * dz);  // the box's top
        if (box_ahead > 1.2 && box_ahead < 1.6 && std::abs(tb * dx) < 0.2) t = tb, label = 20;
        char line[96];
        std::snprintf(line, sizeof line, "%.5f %.5f %.5f %d\n", t * dx, t * dy, t * dz, label);
        pcd += line;
      }
    WriteFile(P(name), pcd);
  }
};

// desk_0 of a generated office (its user sits at (3.0, 11.6) facing +y) with a monitor and a cup
// on it, a person standing beside it, seen by a Kinect at (3.0, 10.5), 1.6 m up, facing +y and
// looking 30 degrees down (--camera-pose 3.0,10.5,1.6,90,30).
sim::RenderedFrame DeskFrame(const io::Mesh& monitor, const io::Mesh& cup, uint64_t frame = 0) {
  sim::OfficeScene scene;
  scene.boxes.push_back({"desk", {2.5, 11.85, 0}, {3.5, 12.45, 0.74}, 0.6, {0.55, 0.4, 0.25}});
  scene.meshes.push_back(sim::PlaceMesh(monitor, {3.0, 12.3, 0.74}, 0, 1, "monitor"));
  scene.meshes.push_back(sim::PlaceMesh(cup, {3.25, 12.0, 0.74}, 0, 1, "cup"));
  const double deg = M_PI / 180;
  return sim::RenderFrame(
      io::CameraConfig{}, geometry::CameraInMap({3.0, 10.5, 1.6}, 90 * deg, 30 * deg),
      {sim::Turned(sim::StandingPose(2.35, 11.7), M_PI / 2)}, {}, scene, {}, 1, frame);
}

TEST_F(Objects, NamesTheFloorAndTheTableAndScoresTheTable) {
  std::filesystem::create_directories(P("in/sub"));
  WriteRoom("in/sub/room.pcd");
  const RunResult r = Hsm({"extract", "objects", P("in"), "--focal-px", "131.25", "--labels",
                           "mosd", "--out", P("out"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::vector<std::string> lines = ReadLines(P("out/planes.jsonl"));
  ASSERT_EQ(lines.size(), 1u);
  const Json rec = Json::parse(lines[0]);
  EXPECT_EQ(rec["cloud"], "sub/room");
  EXPECT_TRUE(rec["floor"].get<bool>());
  const Json& table = rec["planes"][rec["table"].get<int>()];
  EXPECT_EQ(table["kind"], "table");
  EXPECT_NEAR(table["height_m"].get<double>(), 0.75, 0.02);
  EXPECT_NEAR(table["area_m2"].get<double>(), 0.8 - 0.16, 0.1);  // 1.0 x 0.8 m, less the box
  EXPECT_GT(rec["table_iou"].get<double>(), 0.9);
  EXPECT_EQ(rec["objects"], 1);
  EXPECT_EQ(rec["object_score"]["matched"], 1);
  // The box's proposal, then the table as an object of the scene.
  const std::vector<std::string> objects = ReadLines(P("out/objects.jsonl"));
  ASSERT_EQ(objects.size(), 2u);
  const Json box = Json::parse(objects[0]);
  EXPECT_EQ(box["cloud"], "sub/room");
  EXPECT_EQ(box["source"], "proposal");
  EXPECT_TRUE(box["class"].is_null());
  EXPECT_FALSE(box.contains("map"));  // no --camera-pose
  ASSERT_TRUE(box["extent_m"].is_array());
  const Json desk = Json::parse(objects[1]);
  EXPECT_EQ(desk["source"], "plane");
  EXPECT_EQ(desk["class"], "table");
  EXPECT_EQ(desk["support"], rec["table"]);
  EXPECT_NEAR(box["height_m"].get<double>(), 0.15, 0.02);
  const Json s = ReadJson(P("out/summary.json"));
  EXPECT_EQ(s["format"], "hsm.objects-extract");
  EXPECT_EQ(s["object_score"]["f1"], 1.0);
  EXPECT_EQ(s["clouds"], 1);
  EXPECT_EQ(ReadFile(P("out/sub/room.png")).substr(0, 8), kPngSignature);
  EXPECT_NE(ReadFile(P("out/summary.md")).find("| sub/room | "), std::string::npos);
}

// The room as a list of its valid points (the organisation lost): put back on its pixel
// lattice, fitted from the points or given, and segmented as the organised cloud is.
TEST_F(Objects, AListOfPointsIsReGridded) {
  WriteRoom("room.pcd");
  const io::PointCloud room = io::ReadPcd(P("room.pcd"));
  io::PointCloud list;
  for (size_t i = 0; i < room.size(); ++i) {
    if (!room.Valid(i)) continue;
    list.xyz.insert(list.xyz.end(), &room.xyz[3 * i], &room.xyz[3 * i] + 3);
    list.label.push_back(room.label[i]);
  }
  list.width = static_cast<int>(list.label.size());
  list.height = 1;
  io::WritePcd(P("list.pcd"), list);
  RunResult r = Hsm({"extract", "objects", P("room.pcd"), "--focal-px", "131.25", "--labels",
                     "mosd", "--out", P("organised"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  r = Hsm(
      {"extract", "objects", P("list.pcd"), "--labels", "mosd", "--out", P("fitted"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json a = Json::parse(ReadLines(P("organised/planes.jsonl"))[0]);
  const Json b = Json::parse(ReadLines(P("fitted/planes.jsonl"))[0]);
  ASSERT_TRUE(b.contains("regridded")) << b;
  EXPECT_NEAR(b["regridded"]["fx"].get<double>(), 131.25, 0.01);
  EXPECT_TRUE(b["regridded"]["fitted"].get<bool>());
  EXPECT_EQ(b["regridded"]["dropped_points"], 0);
  EXPECT_EQ(b["floor"], a["floor"]);
  EXPECT_EQ(b["planes"].size(), a["planes"].size());
  EXPECT_GT(b["table_iou"].get<double>(), 0.9);
  EXPECT_EQ(b["object_score"]["matched"], 1);
  r = Hsm({"extract", "objects", P("list.pcd"), "--intrinsics", "131.25,131.25,79.5,59.5,160,120",
           "--out", P("given"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json c = Json::parse(ReadLines(P("given/planes.jsonl"))[0]);
  EXPECT_FALSE(c["regridded"]["fitted"].get<bool>());
  EXPECT_EQ(c["width"], 160);
  EXPECT_EQ(c["planes"].size(), a["planes"].size());
  r = Hsm(
      {"extract", "objects", P("list.pcd"), "--intrinsics", "131,131,80,60", "--out", P("bad")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("fx,fy,cx,cy,width,height"), std::string::npos) << r;
}

// A folder of links to clouds kept elsewhere (as a user gathers scenes): the outputs are named
// after the links, inside --out, and nothing is written beside the clouds themselves.
TEST_F(Objects, LinkedCloudsWriteOnlyIntoTheOutputFolder) {
  std::filesystem::create_directories(P("store/deep"));
  std::filesystem::create_directories(P("links"));
  WriteRoom("store/deep/room.pcd");
  std::filesystem::create_symlink(P("store/deep/room.pcd"), P("links/scene.pcd"));
  const RunResult r =
      Hsm({"extract", "objects", P("links"), "--focal-px", "131.25", "--out", P("out"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(std::filesystem::exists(P("out/scene.png")));
  EXPECT_EQ(Json::parse(ReadLines(P("out/planes.jsonl"))[0])["cloud"], "scene");
  for (const auto& e : std::filesystem::directory_iterator(P("store/deep")))
    EXPECT_EQ(e.path().filename(), "room.pcd") << e.path();
}

// A TUM RGB-D sequence of the desk: every second frame becomes an organised cloud (the
// sequence's own intrinsics), named after its rgb timestamp, and the desk is found in each.
TEST_F(Objects, TumSequencesAreReadFrameByFrame) {
  std::filesystem::create_directories(P("m"));
  testing::WriteBoxObj(P("m/monitor.obj"), -0.26, -0.03, 0, 0.26, 0.03, 0.36);
  testing::WriteCylinderObj(P("m/cup.obj"), 0.04, 0.10);
  const io::Mesh monitor = io::ReadMesh(P("m/monitor.obj")), cup = io::ReadMesh(P("m/cup.obj"));
  {
    io::RgbdSequenceWriter w(P("seqs/desk"), io::CameraConfig{});
    for (int i = 0; i < 3; ++i) {
      const sim::RenderedFrame f = DeskFrame(monitor, cup, static_cast<uint64_t>(i));
      w.Write(10.0 + 0.5 * i, f.bgr, f.depth_m);
    }
    w.Close();
  }
  const RunResult r = Hsm({"extract", "objects", P("seqs"), "--frame-stride", "2", "--camera-pose",
                           "3.0,10.5,1.6,90,30", "--out", P("out"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::vector<std::string> planes = ReadLines(P("out/planes.jsonl"));
  ASSERT_EQ(planes.size(), 2u);
  EXPECT_EQ(Json::parse(planes[0])["cloud"], "desk/10.000000");
  EXPECT_EQ(Json::parse(planes[1])["cloud"], "desk/11.000000");
  for (const std::string& line : planes) {
    const Json rec = Json::parse(line);
    EXPECT_TRUE(rec["floor"].get<bool>()) << line;
    ASSERT_GE(rec["table"].get<int>(), 0) << line;
    EXPECT_NEAR(rec["planes"][rec["table"].get<int>()]["height_m"].get<double>(), 0.74, 0.03);
  }
  EXPECT_TRUE(std::filesystem::exists(P("out/desk/10.000000.png")));
  // The sequence named directly, with a trailing slash: still named after its folder, its
  // outputs inside --out.
  const RunResult r2 = Hsm({"extract", "objects", P("seqs/desk/"), "--frame-stride", "3", "--out",
                            P("out2"), "--quiet"});
  ASSERT_EQ(r2.exit_code, 0) << r2;
  EXPECT_EQ(Json::parse(ReadLines(P("out2/planes.jsonl"))[0])["cloud"], "desk/10.000000");
  EXPECT_TRUE(std::filesystem::exists(P("out2/desk/10.000000.png")));
}

TEST_F(Objects, BadInputGivesOneClearError) {
  WriteRoom("room.pcd");
  std::filesystem::create_directories(P("list"));
  // A list of points named on the command line: exit 1 naming it; in a folder: skipped.
  WriteFile(P("list/list.pcd"),
            "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nDATA ascii\n0 0 1\n1 0 1\n");
  RunResult r = Hsm({"extract", "objects", P("list/list.pcd"), "--out", P("o1")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("list.pcd: the cloud is not organised"), std::string::npos) << r;
  std::filesystem::copy_file(P("room.pcd"), P("list/room.pcd"));
  r = Hsm({"extract", "objects", P("list"), "--focal-px", "131.25", "--out", P("o2"), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(ReadJson(P("o2/summary.json"))["skipped_unorganised"].size(), 1u);
  EXPECT_NE(r.err.find("give --intrinsics"), std::string::npos) << r;
  // A broken file, an empty folder, bad flags.
  WriteFile(P("bad.pcd"), "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nDATA binary\n");
  r = Hsm({"extract", "objects", P("bad.pcd"), "--out", P("o3")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("bad.pcd"), std::string::npos) << r;
  std::filesystem::create_directories(P("empty"));
  r = Hsm({"extract", "objects", P("empty"), "--out", P("o4")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("no .pcd file"), std::string::npos) << r;
  r = Hsm({"extract", "objects", P("room.pcd"), "--labels", "osd", "--out", P("o5")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("--labels must be mosd"), std::string::npos) << r;
  // A flat 30 x 30 cloud without labels: nothing to score; 2 x 2: smaller than the normal window.
  std::string flat = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 30\nHEIGHT 30\nDATA ascii\n";
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 30; ++u)
      flat += std::to_string(0.01 * u) + " " + std::to_string(0.01 * v) + " 1\n";
  WriteFile(P("nolabel.pcd"), flat);
  WriteFile(P("tiny.pcd"),
            "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nDATA ascii\n"
            "0 0 1\n0.01 0 1\n0 0.01 1\n0.01 0.01 1\n");
  r = Hsm({"extract", "objects", P("tiny.pcd"), "--out", P("o9")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("smaller than the normal window"), std::string::npos) << r;
  r = Hsm({"extract", "objects", P("nolabel.pcd"), "--labels", "mosd", "--out", P("o8")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("none of the clouds has a label field"), std::string::npos) << r;
  r = Hsm({"extract", "objects", P("nothing.pcd"), "--out", P("o7")});
  EXPECT_EQ(r.exit_code, 2) << r;
}

TEST_F(Objects, RealTabletopAndOfficeClouds) {
  const std::string root = DataDir() + "/objects";
  if (!std::filesystem::exists(root + "/mosd/learn/learn33.pcd")) GTEST_SKIP() << "no objects data";
  const RunResult r =
      Hsm({"extract", "objects", root + "/mosd/learn/learn33.pcd", root + "/scenes/office1.pcd",
           "--labels", "mosd", "--out", P("real"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json s = ReadJson(P("real/summary.json"));
  EXPECT_GE(s["table_iou"]["min"].get<double>(), 0.95);
  EXPECT_EQ(s["scored_clouds"], 1);
  EXPECT_EQ(s["object_score"]["objects"], 5);  // learn33: a bowl, mugs, a tin, a box
  EXPECT_EQ(s["object_score"]["matched"], 5);
  const std::vector<std::string> lines = ReadLines(P("real/planes.jsonl"));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(Json::parse(lines[1])["floor"].get<bool>());  // office1
}

// hsm train objects on a real subset: two apples and two balls, every 12th kept view, two trials.
TEST_F(Objects, TrainObjectsOnRealWashingtonViews) {
  const std::string root = DataDir() + "/objects/uw-rgbd";
  if (!std::filesystem::exists(root + "/apple/apple_1")) GTEST_SKIP() << "no objects data";
  int copied = 0;
  for (const std::string inst : {"apple/apple_1", "apple/apple_2", "ball/ball_1", "ball/ball_2"}) {
    std::vector<std::filesystem::path> depth;
    for (const auto& e : std::filesystem::directory_iterator(root + "/" + inst)) {
      const std::string f = e.path().filename().string();
      if (f.size() > 14 && f.compare(f.size() - 14, 14, "_depthcrop.png") == 0)
        depth.push_back(e.path());
    }
    std::sort(depth.begin(), depth.end());
    std::filesystem::create_directories(P("uw/" + inst));
    for (size_t i = 0; i < depth.size(); i += 12) {
      const std::string prefix = depth[i].string().substr(0, depth[i].string().size() - 13);
      for (const char* part : {"crop.png", "depthcrop.png", "maskcrop.png", "loc.txt"}) {
        const std::filesystem::path src(prefix + part);
        std::filesystem::copy_file(src, P("uw/" + inst + "/" + src.filename().string()));
      }
      ++copied;
    }
  }
  ASSERT_GT(copied, 30);
  RunResult r = Hsm({"train", "objects", "--washington", P("uw"), "--trials", "2", "--threads", "2",
                     "--out", P("train"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json t = ReadJson(P("train/table-4-1.json"));
  ASSERT_EQ(t["rows"].size(), 7u);
  EXPECT_EQ(t["held_out"].size(), 2u);
  for (const Json& row : t["rows"]) {
    EXPECT_EQ(row["accuracy"].size(), 2u);
    if (row["feature"] == "HSSD + Intensity + Depth HSSL") {
      EXPECT_GE(row["mean"], 0.9);
    }
  }
  EXPECT_TRUE(std::filesystem::exists(P("train/confusion-hssd+intensity+depth.png")));
  EXPECT_TRUE(std::filesystem::exists(P("train/confusion-vfh.png")));
  const Json m = ReadJson(P("train/model.json"));
  EXPECT_EQ(m["format"], "hsm.object-model");
  EXPECT_EQ(m["categories"], Json({"apple", "ball"}));
  EXPECT_NE(ReadFile(P("train/report.md")).find("| VFH |"), std::string::npos);
  // The crops themselves into hsm extract objects with the model: one object per view, its mask.
  r = Hsm({"extract", "objects", P("uw/ball/ball_1"), "--model", P("train/model.json"), "--out",
           P("crops"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::vector<std::string> crops = ReadLines(P("crops/objects.jsonl"));
  EXPECT_EQ(crops.size(), ReadLines(P("crops/planes.jsonl")).size());
  ASSERT_GT(crops.size(), 3u);
  int balls = 0;
  for (const std::string& line : crops) {
    const Json o = Json::parse(line);
    EXPECT_EQ(o["source"], "crop");
    balls += o["class"] == "ball";  // seen in training: the model's own views
  }
  EXPECT_EQ(balls, static_cast<int>(crops.size()));

  // One instance of a category left: nothing to hold out, an error naming it; nothing written.
  std::filesystem::remove_all(P("uw/ball/ball_2"));
  r = Hsm({"train", "objects", "--washington", P("uw"), "--out", P("train2"), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("'ball' has 1 groups"), std::string::npos) << r;
  EXPECT_FALSE(std::filesystem::exists(P("train2/model.json")));
}

TEST_F(Objects, TrainObjectsNeedsExactlyOneDataSet) {
  std::filesystem::create_directories(P("a"));
  RunResult r = Hsm({"train", "objects", "--out", P("o")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("--washington DIR, --mosd DIR or --meshes DIR"), std::string::npos) << r;
  r = Hsm({"train", "objects", "--washington", P("a"), "--mosd", P("a"), "--out", P("o")});
  EXPECT_EQ(r.exit_code, 2) << r;
  r = Hsm({"train", "objects", "--washington", P("a"), "--out", P("o")});
  EXPECT_EQ(r.exit_code, 1) << r;  // a folder without views
  EXPECT_NE(r.err.find("no *_depthcrop.png view"), std::string::npos) << r;
  r = Hsm({"train", "objects", "--mosd", P("a"), "--descriptor", "hssd,colour", "--out", P("o")});
  EXPECT_EQ(r.exit_code, 2) << r;
}

// A box-vs-cylinder model from four real mOSD scenes, then every proposal of a fifth classified.
TEST_F(Objects, ProposalsAreClassifiedByATrainedModel) {
  const std::string root = DataDir() + "/objects/mosd/learn";
  if (!std::filesystem::exists(root + "/learn33.pcd")) GTEST_SKIP() << "no objects data";
  std::filesystem::create_directories(P("mosd"));
  for (const char* scene : {"learn0", "learn1", "learn34", "learn35"})
    std::filesystem::copy_file(root + "/" + scene + ".pcd",
                               P(std::string("mosd/") + scene + ".pcd"));
  RunResult r = Hsm(
      {"train", "objects", "--mosd", P("mosd"), "--no-protocol", "--out", P("shapes"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_FALSE(std::filesystem::exists(P("shapes/table-4-1.json")));
  r = Hsm({"extract", "objects", root + "/learn33.pcd", "--model", P("shapes/model.json"), "--out",
           P("classified"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::vector<std::string> lines = ReadLines(P("classified/objects.jsonl"));
  ASSERT_GE(lines.size(), 6u);  // its five objects, one of them in pieces, and the table
  int cylinders = 0;
  for (const std::string& line : lines) {
    const Json o = Json::parse(line);
    if (o["source"] == "plane") continue;
    ASSERT_TRUE(o["class"].is_string()) << line;
    cylinders += o["class"] == "cylinder";
    EXPECT_GE(o["confidence"].get<double>(), 0.5);
    EXPECT_LE(o["confidence"].get<double>(), 1.0);
  }
  EXPECT_GE(cylinders, 4);  // learn33: a bowl, mugs, a tin and a round box
  const Json classes = ReadJson(P("classified/summary.json"))["classes"];
  EXPECT_EQ(classes["cylinder"], cylinders);
  // Not a model: an error naming the file, exit 1.
  WriteFile(P("bad.json"), "{\"format\": \"hsm.object-model\", \"version\": 1}");
  r = Hsm({"extract", "objects", root + "/learn33.pcd", "--model", P("bad.json"), "--out", P("o9"),
           "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find(P("bad.json")), std::string::npos) << r;
  EXPECT_FALSE(std::filesystem::exists(P("o9/objects.jsonl")));
}

// Views rendered from three real meshes (an OBJ of YCB, two COLLADA of Gazebo in other units),
// four directions at each of three camera heights, heights held out.
TEST_F(Objects, TrainObjectsOnRenderedMeshes) {
  const std::string root = DataDir() + "/objects/meshes";
  if (!std::filesystem::exists(root + "/ycb/YcbBanana")) GTEST_SKIP() << "no objects data";
  for (const std::string m : {"ycb/YcbBanana", "gazebo/coke_can", "gazebo/bowl"}) {
    std::filesystem::create_directories(P("meshes/" + m));
    std::filesystem::copy(root + "/" + m, P("meshes/" + m),
                          std::filesystem::copy_options::recursive);
  }
  WriteFile(P("render.yaml"), "recognition:\n  render_azimuths: 4\n");
  RunResult r = Hsm({"train", "objects", "--meshes", P("meshes"), "--config", P("render.yaml"),
                     "--trials", "2", "--threads", "2", "--out", P("rendered"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json t = ReadJson(P("rendered/table-4-1.json"));
  EXPECT_EQ(t["categories"], Json({"YcbBanana", "bowl", "coke_can"}));
  EXPECT_EQ(t["views"], 36);
  EXPECT_EQ(t["groups"], 9);  // three camera heights of each
  for (const Json& held : t["held_out"]) EXPECT_EQ(held.size(), 3u);
  EXPECT_EQ(ReadJson(P("rendered/effective-config.json"))["config"]["render"]["azimuths"], 4);

  // A mesh assimp cannot read: an error naming it, exit 1, nothing written.
  std::filesystem::create_directories(P("meshes/broken"));
  WriteFile(P("meshes/broken/broken.dae"), "<COLLADA");
  r = Hsm({"train", "objects", "--meshes", P("meshes"), "--out", P("rendered2"), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("broken.dae"), std::string::npos) << r;
  EXPECT_FALSE(std::filesystem::exists(P("rendered2/model.json")));
}

// The object channel end to end: meshes of a monitor and a cup -> hsm train objects; an office
// frame rendered with them on desk_0 of a generated office and a person beside it -> hsm extract
// objects (the desk from the plane rules, the monitor and the cup recognised, map frame) -> hsm
// extract groups --objects objects.jsonl (L_i of eq. 2.12, classes through Table 2-1's
// detected_as) -> hsm map-replay: desk_0's work contexts gain, as Table 2-1 says of desks and
// monitors.
TEST_F(Objects, DetectedObjectsMoveTheDeskTowardsWork) {
  std::filesystem::create_directories(P("meshes/monitor"));
  std::filesystem::create_directories(P("meshes/cup"));
  testing::WriteBoxObj(P("meshes/monitor/monitor.obj"), -0.26, -0.03, 0, 0.26, 0.03, 0.36);
  testing::WriteCylinderObj(P("meshes/cup/cup.obj"), 0.04, 0.10);
  WriteFile(P("r.yaml"), "recognition:\n  render_azimuths: 8\n");
  RunResult r = Hsm({"train", "objects", "--meshes", P("meshes"), "--config", P("r.yaml"),
                     "--no-protocol", "--out", P("model"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;

  // desk_0 of the generated office: its user sits at (3.0, 11.6) facing +y.
  ASSERT_NO_FATAL_FAILURE(Generate("office", 3, 1, 2));
  const sim::RenderedFrame f = DeskFrame(io::ReadMesh(P("meshes/monitor/monitor.obj")),
                                         io::ReadMesh(P("meshes/cup/cup.obj")));
  io::RgbdImages images;
  images.rgb = f.bgr;
  images.depth_m = f.depth_m;
  const io::PointCloud c = io::RgbdToCloud(images, io::CameraConfig{});
  io::WritePcd(P("frame.pcd"), c);
  r = Hsm({"extract", "objects", P("frame.pcd"), "--model", P("model/model.json"), "--camera-pose",
           "3.0,10.5,1.6,90,30", "--out", P("objects"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  std::map<std::string, Json> found;
  for (const std::string& line : ReadLines(P("objects/objects.jsonl"))) {
    const Json o = Json::parse(line);
    found[o["class"].get<std::string>()] = o;
  }
  ASSERT_EQ(found.size(), 3u) << ReadFile(P("objects/objects.jsonl"));
  const auto near = [](const Json& o, double x, double y) {
    return std::hypot(o["map"]["centroid"][0].get<double>() - x,
                      o["map"]["centroid"][1].get<double>() - y) < 0.1;
  };
  EXPECT_TRUE(near(found.at("monitor"), 3.0, 12.3)) << found.at("monitor");
  EXPECT_TRUE(near(found.at("cup"), 3.25, 12.0)) << found.at("cup");
  EXPECT_TRUE(near(found.at("table"), 3.0, 12.15)) << found.at("table");
  EXPECT_NEAR(found.at("table")["map"]["centroid"][2].get<double>(), 0.74, 0.03);

  // L_i for every person of the robot's log, from the detected objects.
  r = Hsm({"extract", "groups", P("office/observations.jsonl"), "--map", P("office/office.yaml"),
           "--objects", P("objects/objects.jsonl"), "--out", P("ev"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json prior = ReadJson(P("ev/objects-logistic.json"));
  for (const char* s : {"L.desk", "L.monitor", "L.drink"})
    EXPECT_TRUE(prior["sources"].contains(s)) << s << prior.dump();
  // The same objects seen twice (two frames) count once.
  WriteFile(P("objects/twice.jsonl"),
            ReadFile(P("objects/objects.jsonl")) + ReadFile(P("objects/objects.jsonl")));
  r = Hsm({"extract", "groups", P("office/observations.jsonl"), "--map", P("office/office.yaml"),
           "--objects", P("objects/twice.jsonl"), "--out", P("ev-twice"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  {
    const auto once = ReadLines(P("ev/observations.evidence.jsonl"));
    const auto twice = ReadLines(P("ev-twice/observations.evidence.jsonl"));
    ASSERT_EQ(once.size(), twice.size());
    for (size_t i = 1; i < once.size(); ++i) EXPECT_EQ(once[i], twice[i]) << i;
  }
  r = Hsm({"extract", "groups", P("office/observations.jsonl"), "--map", P("office/office.yaml"),
           "--out", P("ev-none"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  // One model on day and week maps (the simulator's): the desk's context is then not yet sure
  // from the posture evidence alone, and the objects' evidence shows.
  const std::string flat_h =
      "  model_choice: {candidates: []}\n"
      "  periodicities: [{name: day}, {name: week, period_s: 604800}]\n"
      "  logistic:\n"
      "    H.mprox: {w: [0, 0, 0, 0, 0, 0], b: [0, 0, 0, 0, 0, 0]}\n"
      "    H.ord: {w: [0, 0, 0, 0, 0, 0], b: [0, 0, 0, 0, 0, 0]}\n"
      "    H.maxprox: {w: [0, 0, 0, 0, 0, 0], b: [0, 0, 0, 0, 0, 0]}\n";
  WriteFile(P("with.yaml"),
            "mapping:\n  logistic_model: " + P("ev/objects-logistic.json") + "\n" + flat_h);
  WriteFile(P("without.yaml"), "mapping:\n" + flat_h);
  std::map<std::string, double> work;
  for (const std::string run : {"with", "without"}) {
    const std::string log = run == "with" ? P("ev/observations.evidence.jsonl")
                                          : P("ev-none/observations.evidence.jsonl");
    r = Hsm({"map-replay", "--log", log, "--map", P("office/office.yaml"), "--places",
             P("office/places.yaml"), "--config", P(run + ".yaml"), "--out", P("map-" + run),
             "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r;
    r = Hsm({"map-query", P("map-" + run + "/maps.json"), "--place", "desk_0", "--time",
             "day 0 10:30", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r;
    const Json d = Json::parse(r.out)["results"][0]["distribution"];
    work[run] = d["concentrating"].get<double>() + d["tired"].get<double>();
  }
  EXPECT_GT(work["with"], work["without"] + 0.02) << work["with"] << " vs " << work["without"];

  // Objects without a map frame (no --camera-pose) cannot be placed: an error naming the line.
  r = Hsm({"extract", "objects", P("frame.pcd"), "--model", P("model/model.json"), "--out",
           P("objects-camera"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  r = Hsm({"extract", "groups", P("office/observations.jsonl"), "--objects",
           P("objects-camera/objects.jsonl"), "--out", P("ev-bad"), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("objects.jsonl:1: the object has no map-frame position"), std::string::npos)
      << r;
  r = Hsm({"extract", "objects", P("frame.pcd"), "--camera-pose", "3,10.5,1.6,90", "--out",
           P("o-bad"), "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("x,y,z,yaw,pitch[,roll]"), std::string::npos) << r;
}

}  // namespace objects_e2e
}  // namespace hsm::e2e
