#include "hsm/grid/places.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "grid/grid_test_util.h"
#include "hsm/core/error.h"
#include "hsm/grid/occupancy_grid.h"

namespace hsm::grid {
namespace {

using testing::FreeGrid;

TEST(PlaceSet, GridFromOccupancy) {
  const PlaceSet p = PlaceSet::Grid(FreeGrid(962, 1088, 0.05, {-3.0, 2.0, 0.0}), 0.5);
  EXPECT_EQ(p.kind(), PlaceSet::Kind::kGrid);
  EXPECT_EQ(p.width(), 97);    // ceil(48.1 / 0.5)
  EXPECT_EQ(p.height(), 109);  // ceil(54.4 / 0.5)
  EXPECT_EQ(p.size(), 97 * 109);
  EXPECT_EQ(p.origin(), Eigen::Vector2d(-3.0, 2.0));
  // Exact multiples do not gain a column from rounding.
  EXPECT_EQ(PlaceSet::Grid(FreeGrid(1000, 30, 0.05), 0.5).width(), 100);
  EXPECT_EQ(PlaceSet::Grid(FreeGrid(1000, 30, 0.05), 0.5).height(), 3);
  EXPECT_EQ(PlaceSet::Grid(FreeGrid(7, 3, 0.1), 0.1).width(), 7);
  // Finer than the occupancy grid, or a yawed map: ConfigError.
  EXPECT_THROW(PlaceSet::Grid(FreeGrid(10, 10, 0.05), 0.04), ConfigError);
  EXPECT_THROW(PlaceSet::Grid(FreeGrid(10, 10, 0.05, {0.0, 0.0, 0.1}), 0.5), ConfigError);
  EXPECT_THROW(PlaceSet::Grid(FreeGrid(10, 10, 0.05), 0.0), ConfigError);
  EXPECT_THROW(PlaceSet::Grid(FreeGrid(10, 10, 0.05), NAN), ConfigError);
}

TEST(PlaceSet, GridGeometryAndNames) {
  const PlaceSet p = PlaceSet::Grid(Eigen::Vector2d(1.0, -1.0), 0.5, 4, 3);
  EXPECT_EQ(p.size(), 12);
  EXPECT_EQ(p.CellOf(3, 2), 11);
  EXPECT_EQ(p.Ix(7), 3);
  EXPECT_EQ(p.Iy(7), 1);
  EXPECT_EQ(p.Name(7), "3,1");
  EXPECT_EQ(p.Find("3,1"), 7);
  EXPECT_EQ(p.Find("0,0"), 0);
  EXPECT_FALSE(p.Find("4,0"));
  EXPECT_FALSE(p.Find("0,3"));
  EXPECT_FALSE(p.Find("-1,0"));
  EXPECT_FALSE(p.Find("1, 2"));
  EXPECT_FALSE(p.Find("1,2x"));
  EXPECT_FALSE(p.Find("12"));
  EXPECT_FALSE(p.Find(""));
  EXPECT_EQ(p.CellAt(1.0, -1.0), 0);
  EXPECT_EQ(p.CellAt(2.9, 0.4), p.CellOf(3, 2));
  EXPECT_FALSE(p.CellAt(3.0, 0.0));  // x = 3 is the far edge
  EXPECT_FALSE(p.CellAt(0.99, 0.0));
  EXPECT_FALSE(p.CellAt(NAN, 0.0));
  const auto c = p.Center(p.CellOf(2, 1));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->x(), 2.25, 1e-12);
  EXPECT_NEAR(c->y(), -0.25, 1e-12);
  EXPECT_THROW(p.Name(12), DataError);
  EXPECT_THROW(p.Center(-1), DataError);
  EXPECT_THROW(PlaceSet::Grid(Eigen::Vector2d(0, 0), 0.5, 0, 3), ConfigError);
}

TEST(PlaceSet, Named) {
  const PlaceSet p = PlaceSet::Named({
      Place{"kitchen", geometry::Pose2{1.0, 2.0, 0.5}, {}},
      Place{"office", std::nullopt, {{0.0, 0.0}, {4.0, 0.0}, {4.0, 2.0}, {0.0, 2.0}}},
      Place{"corridor", std::nullopt, {}},
      Place{"triangle", std::nullopt, {{10.0, 0.0}, {13.0, 0.0}, {10.0, 3.0}}},
  });
  EXPECT_EQ(p.kind(), PlaceSet::Kind::kNamed);
  EXPECT_EQ(p.size(), 4);
  EXPECT_EQ(p.Name(1), "office");
  EXPECT_EQ(p.Find("corridor"), 2);
  EXPECT_FALSE(p.Find("attic"));
  EXPECT_EQ(p.place(0).pose->theta, 0.5);
  EXPECT_EQ(*p.Center(0), Eigen::Vector2d(1.0, 2.0));
  EXPECT_TRUE(p.Center(1)->isApprox(Eigen::Vector2d(2.0, 1.0)));
  EXPECT_FALSE(p.Center(2));
  EXPECT_TRUE(p.Center(3)->isApprox(Eigen::Vector2d(11.0, 1.0)));
  EXPECT_EQ(p.CellAt(3.0, 1.0), 1);
  EXPECT_EQ(p.CellAt(10.5, 0.5), 3);
  EXPECT_FALSE(p.CellAt(12.5, 2.5));
  EXPECT_FALSE(p.CellAt(-1.0, 1.0));

  const PlaceSet names = PlaceSet::Named(std::vector<std::string>{"a", "b"});
  EXPECT_EQ(names.size(), 2);
  EXPECT_EQ(names.Find("b"), 1);
  EXPECT_FALSE(names.Center(0));
  EXPECT_THROW(PlaceSet::Named(std::vector<std::string>{"a", "a"}), ConfigError);
  EXPECT_THROW(PlaceSet::Named(std::vector<std::string>{"a", ""}), ConfigError);
  EXPECT_THROW(PlaceSet::Named({Place{"x", geometry::Pose2{NAN, 0.0, 0.0}, {}}}), ConfigError);
}

}  // namespace
}  // namespace hsm::grid
