// End-to-end tests of hsm extract objects: a small ascii cloud of a floor, a table and a box on
// it written here, the real mOSD and office clouds when present, and bad input.
#include <cmath>
#include <filesystem>
#include <string>

#include "e2e/e2e_util.h"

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
  const std::vector<std::string> objects = ReadLines(P("out/objects.jsonl"));
  ASSERT_EQ(objects.size(), 1u);
  const Json box = Json::parse(objects[0]);
  EXPECT_EQ(box["cloud"], "sub/room");
  EXPECT_TRUE(box["class"].is_null());
  EXPECT_NEAR(box["height_m"].get<double>(), 0.15, 0.02);
  const Json s = ReadJson(P("out/summary.json"));
  EXPECT_EQ(s["format"], "hsm.objects-extract");
  EXPECT_EQ(s["object_score"]["f1"], 1.0);
  EXPECT_EQ(s["clouds"], 1);
  EXPECT_EQ(ReadFile(P("out/sub/room.png")).substr(0, 8), kPngSignature);
  EXPECT_NE(ReadFile(P("out/summary.md")).find("| sub/room | "), std::string::npos);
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
  ASSERT_GE(lines.size(), 5u);  // its five objects, one of them in pieces
  int cylinders = 0;
  for (const std::string& line : lines) {
    const Json o = Json::parse(line);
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

}  // namespace objects_e2e
}  // namespace hsm::e2e
