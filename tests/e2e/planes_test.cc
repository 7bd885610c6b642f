// End-to-end tests of hsm extract planes: a small ascii cloud of a floor and a table written
// here, the real mOSD and office clouds when present, and bad input.
#include <cmath>
#include <filesystem>
#include <string>

#include "e2e/e2e_util.h"

namespace hsm::e2e {
namespace planes_e2e {

class Planes : public HsmTest {
 protected:
  // An organised 160 x 120 ascii PCD (f = 131.25 px) of a camera 1.3 m above a floor, looking
  // 30 degrees down at a table top 0.75 m high; the table's points labelled 5, the floor's 1.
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
        int label = 1;
        const double tt = -0.55 / du, ahead = tt * (fy * dy + fz * dz);
        if (ahead > 1.0 && ahead < 1.8 && std::abs(tt * dx) < 0.5) t = tt, label = 5;
        char line[96];
        std::snprintf(line, sizeof line, "%.5f %.5f %.5f %d\n", t * dx, t * dy, t * dz, label);
        pcd += line;
      }
    WriteFile(P(name), pcd);
  }
};

TEST_F(Planes, NamesTheFloorAndTheTableAndScoresTheTable) {
  std::filesystem::create_directories(P("in/sub"));
  WriteRoom("in/sub/room.pcd");
  const RunResult r = Hsm({"extract", "planes", P("in"), "--focal-px", "131.25", "--table-labels",
                           "5", "--out", P("out"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::vector<std::string> lines = ReadLines(P("out/planes.jsonl"));
  ASSERT_EQ(lines.size(), 1u);
  const Json rec = Json::parse(lines[0]);
  EXPECT_EQ(rec["cloud"], "sub/room");
  EXPECT_TRUE(rec["floor"].get<bool>());
  const Json& table = rec["planes"][rec["table"].get<int>()];
  EXPECT_EQ(table["kind"], "table");
  EXPECT_NEAR(table["height_m"].get<double>(), 0.75, 0.02);
  EXPECT_NEAR(table["area_m2"].get<double>(), 0.8, 0.1);  // 1.0 x 0.8 m
  EXPECT_GT(rec["table_iou"].get<double>(), 0.95);
  const Json s = ReadJson(P("out/summary.json"));
  EXPECT_EQ(s["format"], "hsm.planes-extract");
  EXPECT_EQ(s["clouds"], 1);
  EXPECT_EQ(ReadFile(P("out/sub/room.png")).substr(0, 8), kPngSignature);
  EXPECT_NE(ReadFile(P("out/summary.md")).find("| sub/room | "), std::string::npos);
}

TEST_F(Planes, BadInputGivesOneClearError) {
  WriteRoom("room.pcd");
  std::filesystem::create_directories(P("list"));
  // A list of points named on the command line: exit 1 naming it; in a folder: skipped.
  WriteFile(P("list/list.pcd"),
            "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nDATA ascii\n0 0 1\n1 0 1\n");
  RunResult r = Hsm({"extract", "planes", P("list/list.pcd"), "--out", P("o1")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("list.pcd: the cloud is not organised"), std::string::npos) << r;
  std::filesystem::copy_file(P("room.pcd"), P("list/room.pcd"));
  r = Hsm({"extract", "planes", P("list"), "--focal-px", "131.25", "--out", P("o2"), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(ReadJson(P("o2/summary.json"))["skipped_unorganised"].size(), 1u);
  // A broken file, an empty folder, bad flags.
  WriteFile(P("bad.pcd"), "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nDATA binary\n");
  r = Hsm({"extract", "planes", P("bad.pcd"), "--out", P("o3")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("bad.pcd"), std::string::npos) << r;
  std::filesystem::create_directories(P("empty"));
  r = Hsm({"extract", "planes", P("empty"), "--out", P("o4")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("no .pcd file"), std::string::npos) << r;
  r = Hsm({"extract", "planes", P("room.pcd"), "--table-labels", "9-1", "--out", P("o5")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("--table-labels"), std::string::npos) << r;
  r = Hsm({"extract", "planes", P("room.pcd"), "--table-labels", "7", "--out", P("o6")});
  EXPECT_EQ(r.exit_code, 1) << r;  // no point has label 7
  EXPECT_NE(r.err.find("no point has a label in 7-7"), std::string::npos) << r;
  r = Hsm({"extract", "planes", P("nothing.pcd"), "--out", P("o7")});
  EXPECT_EQ(r.exit_code, 2) << r;
}

TEST_F(Planes, RealTabletopAndOfficeClouds) {
  const std::string root = DataDir() + "/objects";
  if (!std::filesystem::exists(root + "/mosd/learn/learn33.pcd")) GTEST_SKIP() << "no objects data";
  const RunResult r =
      Hsm({"extract", "planes", root + "/mosd/learn/learn33.pcd", root + "/scenes/office1.pcd",
           "--table-labels", "1-9", "--out", P("real"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json s = ReadJson(P("real/summary.json"));
  EXPECT_GE(s["table_iou"]["min"].get<double>(), 0.95);
  EXPECT_EQ(s["table_scored_clouds"], 1);
  const std::vector<std::string> lines = ReadLines(P("real/planes.jsonl"));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(Json::parse(lines[1])["floor"].get<bool>());  // office1
}

}  // namespace planes_e2e
}  // namespace hsm::e2e
