// Planes and their names (perception/planes.h) on a ray-cast room and on the real clouds of
// $HSM_DATA/objects.
#include "hsm/perception/planes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::perception {
namespace planes_test {

using testing::ThrowsWith;

// An organised 320 x 240 cloud (f = 262.5 px) of a camera 1.3 m above the floor, pitched down
// by `pitch_deg`: the floor, a 1.2 x 0.8 m table top 0.75 m high 1.2-2.0 m ahead, and a wall
// 3.5 m ahead. Points beyond 6 m are invalid (NaN).
io::PointCloud Room(double pitch_deg, bool with_floor = true) {
  const double th = pitch_deg * std::numbers::pi / 180;
  const Eigen::Vector3d up(0, -std::cos(th), -std::sin(th));
  const Eigen::Vector3d fwd(0, -std::sin(th), std::cos(th));
  io::PointCloud c;
  c.width = 320;
  c.height = 240;
  const double f = 262.5, cx = 159.5, cy = 119.5;
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const Eigen::Vector3d d = Eigen::Vector3d((u - cx) / f, (v - cy) / f, 1).normalized();
      double t = std::numeric_limits<double>::infinity();
      const double du = up.dot(d), df = fwd.dot(d);
      if (with_floor && du < 0) t = std::min(t, -1.3 / du);
      if (du < 0) {
        const double tt = -0.55 / du;
        const Eigen::Vector3d x = tt * d;
        const double ahead = fwd.dot(x);
        if (ahead > 1.2 && ahead < 2.0 && std::abs(x.x()) < 0.6) t = std::min(t, tt);
      }
      if (df > 0) t = std::min(t, 3.5 / df);
      Eigen::Vector3d x = t * d;
      if (!(x.norm() < 6)) x.setConstant(std::numeric_limits<double>::quiet_NaN());
      c.xyz.push_back(static_cast<float>(x.x()));
      c.xyz.push_back(static_cast<float>(x.y()));
      c.xyz.push_back(static_cast<float>(x.z()));
    }
  return c;
}

const Plane* Find(const PlaneSegmentation& s, PlaneKind k) {
  for (const Plane& p : s.planes)
    if (p.kind == k) return &p;
  return nullptr;
}

TEST(Planes, NamesTheFloorTheTableAndTheWallOfARoom) {
  for (double pitch : {10.0, 30.0}) {
    const PlaneSegmentation s = SegmentPlanes(Room(pitch), PlaneOptions{}, 262.5);
    const double th = pitch * std::numbers::pi / 180;
    EXPECT_TRUE(s.up_from_plane) << pitch;
    EXPECT_GT(s.up.dot(Eigen::Vector3d(0, -std::cos(th), -std::sin(th))), std::cos(0.02));
    ASSERT_TRUE(s.floor) << pitch;
    const Plane* floor = Find(s, PlaneKind::kFloor);
    const Plane* table = Find(s, PlaneKind::kTable);
    const Plane* wall = Find(s, PlaneKind::kWall);
    ASSERT_TRUE(floor && table && wall) << pitch;
    EXPECT_NEAR(floor->offset, 1.3, 0.01);  // the camera's height above it
    EXPECT_NEAR(table->height_m, 0.75, 0.02) << pitch;
    EXPECT_NEAR(table->area_m2, 0.96, 0.1) << pitch;  // 1.2 x 0.8 m
    EXPECT_NEAR(std::max(table->extent_m.x(), table->extent_m.y()), 1.2, 0.05);
    EXPECT_NEAR(wall->offset, 3.5, 0.02);
    EXPECT_LT(std::abs(wall->normal.dot(s.up)), 0.05);
    EXPECT_EQ(s.planes[s.table].kind, PlaneKind::kTable);
  }
}

TEST(Planes, WithoutAFloorTheSupportingSurfaceIsTheTable) {
  // Only the table and the wall: the floor is out of view, as in a cropped tabletop scene. The
  // table is the largest horizontal plane below the camera; heights are below the camera.
  const PlaneSegmentation s = SegmentPlanes(Room(40, false), PlaneOptions{}, 262.5);
  EXPECT_FALSE(s.floor);
  ASSERT_GE(s.table, 0);
  EXPECT_NEAR(s.planes[s.table].height_m, -0.55, 0.02);
}

TEST(Planes, BadInputAndOptions) {
  io::PointCloud list = Room(30);
  list.width = static_cast<int>(list.size());
  list.height = 1;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { SegmentPlanes(list, {}); }, {"organised"}));
  io::PointCloud empty = Room(30);
  for (float& v : empty.xyz) v = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(ThrowsWith<DataError>([&] { SegmentPlanes(empty, {}); }, {"no valid point"}));
  PlaneOptions o;
  o.max_curvature = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"planes.max_curvature"}));
  o = {};
  o.table_min_height_m = 2;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"table_min_height_m"}));
  const Config c = Config::Parse("min_inliers: 500\nmax_curvature: 0.01\n", "test");
  o = {};
  ReadPlaneOptions(c, &o);
  EXPECT_EQ(o.min_inliers, 500);
  EXPECT_EQ(o.max_curvature, 0.01);
  EXPECT_EQ(PlaneKindName(PlaneKind::kTable), "table");
}

// Every mOSD learn scene: the table plane against the points labelled 1-9 (the table's parts),
// point IoU >= 0.95 each (measured: 0.973 to 0.997); office1: a floor about 1.4 m below the
// camera, the wall facing it and the cluttered desk.
TEST(PlanesRealData, MosdTablesAndTheOfficeFloor) {
  const std::string root = testing::DataDir() + "/objects";
  if (!std::filesystem::exists(root + "/mosd/learn")) GTEST_SKIP() << "no objects data at " << root;
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(root + "/mosd/learn")) {
    const io::PointCloud c = io::ReadPcd(e.path().string());
    const PlaneSegmentation s = SegmentPlanes(c, PlaneOptions{});
    ASSERT_GE(s.table, 0) << e.path();
    EXPECT_FALSE(s.floor) << e.path();  // cropped away in mOSD
    std::vector<char> mine(c.size(), 0);
    for (int i : s.planes[s.table].inliers) mine[i] = 1;
    long inter = 0, uni = 0;
    for (size_t i = 0; i < c.size(); ++i) {
      const bool t = c.label[i] >= 1 && c.label[i] <= 9;
      inter += t && mine[i];
      uni += t || mine[i];
    }
    EXPECT_GE(static_cast<double>(inter) / uni, 0.95) << e.path();
    ++scenes;
  }
  EXPECT_EQ(scenes, 24);
  const PlaneSegmentation office = SegmentPlanes(io::ReadPcd(root + "/scenes/office1.pcd"), {});
  ASSERT_TRUE(office.floor);
  const Plane* floor = Find(office, PlaneKind::kFloor);
  EXPECT_NEAR(floor->offset, 1.4, 0.15);
  bool back_wall = false;  // the door's wall, 4-5 m ahead, facing the camera
  for (const Plane& p : office.planes)
    back_wall |= p.kind == PlaneKind::kWall && std::abs(p.normal.z()) > 0.95 && p.offset > 3.5;
  EXPECT_TRUE(back_wall);
  // The desk at the left, under a keyboard, papers and binders, with monitors on it: a cluttered
  // table 0.6-0.9 m above the floor (measured 0.80 m, 1.07 x 0.30 m across, 0.15 m2 of cells:
  // only its near strip shows at the image's edge), left of the camera.
  const Plane* desk = nullptr;
  for (const Plane& p : office.planes)
    if (p.kind == PlaneKind::kTable && p.cluttered) desk = &p;
  ASSERT_NE(desk, nullptr);
  EXPECT_GE(desk->height_m, 0.6);
  EXPECT_LE(desk->height_m, 0.9);
  EXPECT_GE(desk->area_m2, 0.1);
  EXPECT_LT(desk->centroid.x(), -0.5);
  EXPECT_GT(desk->extent_m.x(), 0.8);
  EXPECT_NEAR(desk->normal.dot(office.up), 1, 1e-9);
}

}  // namespace planes_test
}  // namespace hsm::perception
