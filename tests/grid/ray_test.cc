#include "hsm/grid/ray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "common/test_util.h"
#include "grid/grid_test_util.h"
#include "hsm/core/error.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/grid/places.h"

namespace hsm::grid {
namespace {

using testing::Draw;

std::set<std::pair<int, int>> AsSet(const std::vector<Eigen::Vector2i>& cells) {
  std::set<std::pair<int, int>> s;
  for (const auto& c : cells) s.emplace(c.x(), c.y());
  return s;
}

using Cells = std::vector<std::pair<int, int>>;
Cells AsList(const std::vector<Eigen::Vector2i>& cells) {
  Cells out;
  for (const auto& c : cells) out.emplace_back(c.x(), c.y());
  return out;
}

TEST(Traversal, HandComputedCells) {
  const OccupancyGrid g = Draw({"....", "....", "...."});
  // Slope 1/2 from (0.5, 0.5): crosses x = 1 at t = 0.25, y = 1 at t = 0.5, x = 2 at t = 0.75.
  EXPECT_EQ(AsList(TraversedCells(g, {0.5, 0.5}, {2.5, 1.5})),
            (Cells{{0, 0}, {1, 0}, {1, 1}, {2, 1}}));
  // Backwards: the same cells, reversed.
  EXPECT_EQ(AsList(TraversedCells(g, {2.5, 1.5}, {0.5, 0.5})),
            (Cells{{2, 1}, {1, 1}, {1, 0}, {0, 0}}));
  // Through a corner: both side cells, then the diagonal one.
  EXPECT_EQ(AsList(TraversedCells(g, {0.5, 0.5}, {1.5, 1.5})),
            (Cells{{0, 0}, {1, 0}, {0, 1}, {1, 1}}));
  EXPECT_EQ(AsList(TraversedCells(g, {1.5, 1.5}, {0.5, 0.5})),
            (Cells{{1, 1}, {0, 1}, {1, 0}, {0, 0}}));
  // Within one cell, and a vertical segment.
  EXPECT_EQ(AsList(TraversedCells(g, {0.2, 0.3}, {0.7, 0.9})), (Cells{{0, 0}}));
  EXPECT_EQ(AsList(TraversedCells(g, {3.5, 2.9}, {3.5, 0.1})), (Cells{{3, 2}, {3, 1}, {3, 0}}));
  // Leaving the grid: the traversal visits outside cells too.
  EXPECT_EQ(AsList(TraversedCells(g, {0.5, 0.5}, {-1.5, 0.5})), (Cells{{0, 0}, {-1, 0}, {-2, 0}}));
}

TEST(Traversal, YawedAndScaledGrid) {
  // Resolution 0.5 m, origin at (10, 0) rotated 90 deg: map +y is grid +x, map -x is grid +y.
  const OccupancyGrid g = Draw({"...", "..."}, 0.5, {10.0, 0.0, M_PI / 2});
  EXPECT_EQ(AsList(TraversedCells(g, {9.75, 0.25}, {9.75, 1.25})), (Cells{{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_EQ(AsList(TraversedCells(g, {9.75, 0.25}, {9.25, 0.25})), (Cells{{0, 0}, {0, 1}}));
}

TEST(Traversal, RejectsNonFinite) {
  const OccupancyGrid g = Draw({".."});
  EXPECT_THROW(TraversedCells(g, {NAN, 0.5}, {0.5, 0.5}), DataError);
  EXPECT_THROW(LineOfSight(g, {0.5, 0.5}, {INFINITY, 0.5}), DataError);
}

TEST(LineOfSight, BlockedAndUnblocked) {
  const OccupancyGrid g = Draw({
      ".....",  // iy = 4: the gap
      "..#..",  // iy = 3
      "..#..",  // iy = 2
      "..#?.",  // iy = 1
      "..#..",  // iy = 0
  });
  EXPECT_FALSE(LineOfSight(g, {0.5, 0.5}, {4.5, 0.5}));  // through the wall
  EXPECT_FALSE(LineOfSight(g, {4.5, 0.5}, {0.5, 0.5}));
  EXPECT_TRUE(LineOfSight(g, {0.5, 4.5}, {4.5, 4.5}));  // along the gap
  EXPECT_TRUE(LineOfSight(g, {0.5, 0.5}, {1.5, 3.5}));  // on one side
  EXPECT_TRUE(LineOfSight(g, {1.5, 4.5}, {3.5, 4.2}));
  EXPECT_FALSE(LineOfSight(g, {1.5, 3.5}, {3.5, 4.5}));  // clips the wall's top cell (2, 3)
  EXPECT_TRUE(LineOfSight(g, {1.0, 1.0}, {1.0, 1.0}));   // a point sees itself
  EXPECT_FALSE(LineOfSight(g, {2.5, 2.5}, {2.5, 2.5}));  // ... unless it is in a wall
  // Unknown cells block only on request.
  EXPECT_TRUE(LineOfSight(g, {3.5, 0.5}, {3.5, 2.5}));
  EXPECT_FALSE(LineOfSight(g, {3.5, 0.5}, {3.5, 2.5}, /*unknown_blocks=*/true));
  // Outside the grid counts as blocked.
  EXPECT_FALSE(LineOfSight(g, {0.5, 0.5}, {-0.5, 0.5}));
  EXPECT_FALSE(LineOfSight(g, {0.5, 4.5}, {0.5, 5.0}));
  EXPECT_FALSE(LineOfSight(g, {-3.0, 4.5}, {0.5, 4.5}));
}

TEST(LineOfSight, CornersAreSymmetricAndConservative) {
  // A diagonal wall of two cells touching at a corner: no ray slips between them.
  const OccupancyGrid diag = Draw({"#.", ".#"});  // (0, 1) and (1, 0) occupied
  EXPECT_FALSE(LineOfSight(diag, {0.5, 0.5}, {1.5, 1.5}));
  EXPECT_FALSE(LineOfSight(diag, {1.5, 1.5}, {0.5, 0.5}));
  // One occupied cell touching the segment at a corner blocks both ways.
  const OccupancyGrid one = Draw({"..", ".#"});  // (1, 0) occupied
  EXPECT_FALSE(LineOfSight(one, {0.5, 0.5}, {1.5, 1.5}));
  EXPECT_FALSE(LineOfSight(one, {1.5, 1.5}, {0.5, 0.5}));
  EXPECT_TRUE(LineOfSight(one, {0.5, 0.5}, {1.4, 1.5}));  // passes left of the corner
}

TEST(LineOfSight, SymmetricOnRandomSegments) {
  std::vector<std::string> rows(20, std::string(20, '.'));
  unsigned s = 12345;
  auto next = [&] { return (s = s * 1103515245u + 12345u) >> 8; };
  for (auto& r : rows) {
    for (auto& c : r) c = next() % 7 == 0 ? '#' : '.';
  }
  const OccupancyGrid g = Draw(rows, 0.25, {1.0, -2.0, 0.3});
  for (int i = 0; i < 2000; ++i) {
    // Cell centres, so that exact corner crossings (45 degree segments) are common.
    const auto c1 = g.CellToWorld(next() % 20, next() % 20);
    const auto c2 = g.CellToWorld(next() % 20, next() % 20);
    EXPECT_EQ(LineOfSight(g, c1, c2), LineOfSight(g, c2, c1)) << i;
    EXPECT_EQ(AsSet(TraversedCells(g, c1, c2)), AsSet(TraversedCells(g, c2, c1))) << i;
  }
}

// --- Nearby region NR(x, y, R) -------------------------------------------------------------

const std::vector<std::string> kWallWithGap = {
    "...#...",  // iy = 6
    "...#...",  // iy = 5
    "...#...",  // iy = 4
    ".......",  // iy = 3: the gap at (3, 3)
    "...#...",  // iy = 2
    "...#...",  // iy = 1
    "...#...",  // iy = 0
};

TEST(NearbyRegion, WallHidesCellsWithinRadius) {
  const OccupancyGrid g = Draw(kWallWithGap);
  // Centre (2.5, 3.5), R = 2.5. Left of the wall: ix = 2 and 1 give iy 1..5, ix = 0 gives 2..4.
  // Through the gap: (3, 3) and (4, 3). (4, 2) and (4, 4) are within R but hidden by (3, 2) and
  // (3, 4); the wall cells themselves are occupied, so not seen.
  std::set<std::pair<int, int>> expected;
  for (int iy = 1; iy <= 5; ++iy) expected.insert({2, iy}), expected.insert({1, iy});
  for (int iy = 2; iy <= 4; ++iy) expected.insert({0, iy});
  expected.insert({3, 3});
  expected.insert({4, 3});
  EXPECT_EQ(AsSet(NearbyCells(g, {2.5, 3.5}, 2.5)), expected);

  // Cross-check against brute force over every cell.
  for (const double r : {0.0, 0.7, 1.5, 2.5, 4.0, 10.0}) {
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(2.5, 3.5), Eigen::Vector2d(0.3, 0.9),
                                     Eigen::Vector2d(5.2, 3.1), Eigen::Vector2d(4.0, 3.0)}) {
      std::set<std::pair<int, int>> brute;
      for (int iy = 0; iy < g.height(); ++iy) {
        for (int ix = 0; ix < g.width(); ++ix) {
          const Eigen::Vector2d w = g.CellToWorld(ix, iy);
          if ((w - c).norm() <= r && LineOfSight(g, c, w)) brute.insert({ix, iy});
        }
      }
      int calls = 0;
      ForEachNearbyCell(g, c, r, [&](int, int) { ++calls; });
      EXPECT_EQ(AsSet(NearbyCells(g, c, r)), brute) << "r " << r << " c " << c.transpose();
      EXPECT_EQ(calls, static_cast<int>(brute.size()));
    }
  }
  EXPECT_TRUE(NearbyCells(g, {3.5, 0.5}, 3.0).empty());   // centre in the wall
  EXPECT_TRUE(NearbyCells(g, {-1.0, 0.5}, 3.0).empty());  // centre outside
  EXPECT_THROW(NearbyCells(g, {1.0, 1.0}, -1.0), DataError);
}

TEST(NearbyRegion, OverPlaceGrid) {
  // Occupancy 8 x 8 at 0.5 m (4 m square) with a wall at x in [2, 2.5); places at 1 m.
  std::vector<std::string> rows(8, "....#...");
  const OccupancyGrid g = Draw(rows, 0.5);
  const PlaceSet places = PlaceSet::Grid(g, 1.0);
  ASSERT_EQ(places.width(), 4);
  // Centres within 1.5 m of (1.5, 1.5): x in {0.5, 1.5, 2.5} x y in {0.5, 1.5, 2.5}; the x = 2.5
  // column is behind the wall.
  const std::vector<CellId> expected = {places.CellOf(0, 0), places.CellOf(1, 0),
                                        places.CellOf(0, 1), places.CellOf(1, 1),
                                        places.CellOf(0, 2), places.CellOf(1, 2)};
  EXPECT_EQ(NearbyPlaces(g, places, {1.5, 1.5}, 1.5), expected);
  // Named places: by pose or polygon centroid; a place without geometry never counts.
  const PlaceSet named = PlaceSet::Named({
      Place{"desk", geometry::Pose2{1.0, 1.0, 0.0}, {}},
      Place{"behind wall", geometry::Pose2{3.0, 1.0, 0.0}, {}},
      Place{"room", std::nullopt, {{0.0, 2.0}, {1.0, 2.0}, {1.0, 3.0}, {0.0, 3.0}}},
      Place{"nowhere", std::nullopt, {}},
  });
  EXPECT_EQ(NearbyPlaces(g, named, {1.5, 1.5}, 2.0), (std::vector<CellId>{0, 2}));
}

// --- Visible cells -------------------------------------------------------------------------

TEST(VisibleCells, FieldOfViewRangeAndOcclusion) {
  std::vector<std::string> rows(10, "..........");
  const OccupancyGrid open = Draw(rows);
  const PlaceSet places = PlaceSet::Grid(open, 1.0);
  auto id = [&](int ix, int iy) { return places.CellOf(ix, iy); };
  // Camera at the centre of cell (5, 5) facing +x, fov 90 deg, range 2 m: offsets within 2 m
  // and |angle| <= 45 deg are (0, 0), (1, 0), (2, 0), (1, 1), (1, -1).
  const geometry::Pose2 cam{5.5, 5.5, 0.0};
  const std::vector<CellId> expected = {id(6, 4), id(5, 5), id(6, 5), id(7, 5), id(6, 6)};
  EXPECT_EQ(VisibleCells(open, places, cam, M_PI / 2, 2.0), expected);
  // Facing -y (theta = -pi/2): offsets (0, -1), (0, -2), (-1, -1), (1, -1) and (0, 0).
  EXPECT_EQ(VisibleCells(open, places, {5.5, 5.5, -M_PI / 2}, M_PI / 2, 2.0),
            (std::vector<CellId>{id(5, 3), id(4, 4), id(5, 4), id(6, 4), id(5, 5)}));
  // A narrow fov keeps the axis only.
  EXPECT_EQ(VisibleCells(open, places, cam, 0.1, 2.0),
            (std::vector<CellId>{id(5, 5), id(6, 5), id(7, 5)}));
  // Full circle of radius 1: the 3 x 3 block minus its corners.
  EXPECT_EQ(VisibleCells(open, places, cam, 2 * M_PI, 1.0),
            (std::vector<CellId>{id(5, 4), id(4, 5), id(5, 5), id(6, 5), id(5, 6)}));
  // An obstacle at (7, 5) hides itself only.
  rows[10 - 1 - 5][7] = '#';
  const OccupancyGrid blocked = Draw(rows);
  EXPECT_EQ(VisibleCells(blocked, places, cam, M_PI / 2, 2.0),
            (std::vector<CellId>{id(6, 4), id(5, 5), id(6, 5), id(6, 6)}));
  // A camera outside the grid sees nothing; bad parameters throw.
  EXPECT_TRUE(VisibleCells(open, places, {-1.0, 5.0, 0.0}, M_PI, 5.0).empty());
  EXPECT_THROW(VisibleCells(open, places, cam, -1.0, 2.0), ConfigError);
  EXPECT_THROW(VisibleCells(open, places, cam, 1.0, NAN), ConfigError);
  EXPECT_THROW(VisibleCells(open, places, {NAN, 0.0, 0.0}, 1.0, 2.0), DataError);
}

TEST(VisibleCells, NamedPlaces) {
  const OccupancyGrid g = Draw({
      "........",
      "...#....",  // (3, 1) occupied
      "........",
  });
  const PlaceSet named = PlaceSet::Named({
      Place{"ahead", geometry::Pose2{4.5, 0.5, 0.0}, {}},   // visible, 3 m ahead
      Place{"behind", geometry::Pose2{0.2, 0.5, 0.0}, {}},  // outside the fov
      Place{"hidden", geometry::Pose2{4.5, 1.5, 0.0}, {}},  // in view, but behind (3, 1)
      Place{"far", geometry::Pose2{6.2, 0.5, 0.0}, {}},     // in view, 4.7 m: out of range
      Place{"no geometry", std::nullopt, {}},               // never visible
      Place{
          "region", std::nullopt, {{3.0, 0.0}, {4.0, 0.0}, {4.0, 1.0}, {3.0, 1.0}}},  // (3.5, 0.5)
  });
  EXPECT_EQ(VisibleCells(g, named, {1.5, 0.5, 0.0}, M_PI / 2, 4.5), (std::vector<CellId>{0, 5}));
  EXPECT_EQ(VisibleCells(g, named, {1.5, 0.5, 0.0}, M_PI / 2, 6.0), (std::vector<CellId>{0, 3, 5}));
}

TEST(VisibleCells, WillowSmoke) {
  const std::string yaml = testing::DataDir() + "/maps/willow/willow-full-0.05.yaml";
  if (!std::filesystem::exists(yaml)) GTEST_SKIP() << "map " << yaml << " is absent (set HSM_DATA)";
  const OccupancyGrid g = LoadOccupancyGrid(yaml);
  const PlaceSet places = PlaceSet::Grid(g, 0.5);
  EXPECT_EQ(places.width(), 97);    // 48.1 m / 0.5 m, rounded up
  EXPECT_EQ(places.height(), 109);  // 54.4 m / 0.5 m, rounded up
  // Some free cell: every visible place must also be in the all-around NR of the same radius.
  std::optional<Eigen::Vector2d> p;
  for (int iy = g.height() / 2; iy < g.height() && !p; ++iy) {
    for (int ix = g.width() / 2; ix < g.width() && !p; ++ix) {
      if (g.IsFree(ix, iy)) p = g.CellToWorld(ix, iy);
    }
  }
  ASSERT_TRUE(p);
  const auto visible = VisibleCells(g, places, {p->x(), p->y(), 0.3}, 1.2, 6.0);
  const auto nearby = NearbyPlaces(g, places, *p, 6.0);
  const auto all_round = VisibleCells(g, places, {p->x(), p->y(), 0.3}, 7.0, 6.0);
  EXPECT_EQ(all_round, nearby);
  EXPECT_FALSE(visible.empty());
  EXPECT_TRUE(std::includes(nearby.begin(), nearby.end(), visible.begin(), visible.end()));
}

TEST(LineOfSightToObject, TheFurnitureUnderAnObjectDoesNotHideIt) {
  // 0.1 m cells: a desk 0.6 m deep (x 0.4 - 1.0 m) on the row of the viewer and the object, and a
  // wall at x 0.2 m on the row above.
  const OccupancyGrid g = Draw({"..#.........", "....######..", "............"}, 0.1);
  const Eigen::Vector2d viewer(0.05, 0.15), monitor(0.85, 0.15);  // at the desk's back edge
  EXPECT_FALSE(LineOfSight(g, viewer, monitor));
  EXPECT_TRUE(LineOfSightToObject(g, viewer, monitor, 0.8));
  EXPECT_FALSE(LineOfSightToObject(g, viewer, monitor, 0.3));  // more desk than the support
  EXPECT_FALSE(LineOfSightToObject(g, viewer, monitor, 0));
  // The wall still hides an object on the desk beyond it.
  EXPECT_FALSE(LineOfSightToObject(g, {0.05, 0.25}, {0.85, 0.15}, 0.8));
  // A free path needs no support, and an object in the open is seen as with LineOfSight.
  EXPECT_TRUE(LineOfSightToObject(g, {0.05, 0.05}, {1.15, 0.05}, 0));
  EXPECT_THROW(LineOfSightToObject(g, viewer, monitor, -1), DataError);
}

}  // namespace
}  // namespace hsm::grid
