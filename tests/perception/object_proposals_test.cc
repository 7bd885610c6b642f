// Object proposals (perception/object_proposals.h) on a ray-cast tabletop: a box and a box
// stacked on it are one piece, which the concave-edge split (LCCP) and the split of what stands
// on a level top each cut in two; a chair-like base stays whole; a lone box
// is never cut; a box that an occluder cuts in two on the image is one proposal, two boxes with
// the table between them stay two; the proposals' points lie above the table.
#include "hsm/perception/object_proposals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hsm/core/error.h"
#include "hsm/geometry/pose.h"

namespace hsm::perception {
namespace object_proposals_test {

struct Aabb {
  Eigen::Vector3d lo, hi;
};

// Ray parameter of the first hit of o + t d with b, infinity for none.
double Hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Aabb& b) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < b.lo[k] || o[k] > b.hi[k]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (b.lo[k] - o[k]) / d[k], c = (b.hi[k] - o[k]) / d[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a), t1 = std::min(t1, c);
  }
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

// A Kinect's organised view (640 x 480, f = 525) from 0.7 m behind and 0.6 m above the centre of
// a 1.2 x 1.0 m table top (z = 0), looking down 40 degrees, of the given boxes on it.
io::PointCloud Tabletop(const std::vector<Aabb>& boxes) {
  const Eigen::Isometry3d pose = geometry::CameraInMap({-0.7, 0, 0.6}, 0, 40 * M_PI / 180);
  const Eigen::Isometry3d camera_from_map = pose.inverse();
  const Aabb table{{-0.6, -0.5, -0.05}, {0.6, 0.5, 0}};
  io::PointCloud c;
  c.width = 640;
  c.height = 480;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d d =
          pose.linear() * Eigen::Vector3d((u - 319.5) / 525, (v - 239.5) / 525, 1);
      double t = Hit(pose.translation(), d, table);
      for (const Aabb& b : boxes) t = std::min(t, Hit(pose.translation(), d, b));
      Eigen::Vector3d x = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
      if (std::isfinite(t)) x = camera_from_map * (pose.translation() + t * d);
      c.xyz.insert(c.xyz.end(), {static_cast<float>(x.x()), static_cast<float>(x.y()),
                                 static_cast<float>(x.z())});
    }
  return c;
}

std::vector<ObjectProposal> Propose(const io::PointCloud& c, bool split, bool merge_occluded = true,
                                    bool split_stacked = false) {
  const PlaneSegmentation s = SegmentPlanes(c, {});
  EXPECT_GE(s.table, 0);
  if (s.table < 0) return {};
  ObjectProposalOptions o;
  o.split_concave = split;
  o.concavity_deg = 20;
  o.merge_occluded = merge_occluded;
  o.split_stacked = split_stacked;
  return ProposeObjects(c, s, s.table, o);
}

// A box standing on a larger box is cut off its top; a lone box, and a chair-like base (a cross
// of two low bars with a column in its middle: the column stands inside the cross's hull, but the
// bars cover little of it), stay whole.
TEST(ObjectProposals, AnObjectStandingOnAnothersTopIsItsOwnProposal) {
  const io::PointCloud stack =
      Tabletop({{{-0.1, -0.12, 0}, {0.1, 0.12, 0.15}}, {{-0.06, -0.08, 0.15}, {0.06, 0.08, 0.27}}});
  const auto parts = Propose(stack, false, true, true);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_NEAR(std::max(parts[0].height_m, parts[1].height_m), 0.27, 0.02);
  EXPECT_NEAR(std::min(parts[0].height_m, parts[1].height_m), 0.15, 0.02);
  EXPECT_EQ(Propose(Tabletop({{{-0.1, -0.12, 0}, {0.1, 0.12, 0.15}}}), false, true, true).size(),
            1u);
  const io::PointCloud base = Tabletop({{{-0.2, -0.02, 0}, {0.2, 0.02, 0.04}},
                                        {{-0.02, -0.2, 0}, {0.02, 0.2, 0.04}},
                                        {{-0.025, -0.025, 0.04}, {0.025, 0.025, 0.3}}});
  EXPECT_EQ(Propose(base, false, true, true).size(), 1u);
}

// A tall thin box in front of a wide low one hides the low box's middle from top to bottom.
TEST(ObjectProposals, AnObjectCutInTwoByAnOccluderIsOneProposal) {
  const Aabb occluder{{-0.28, -0.03, 0}, {-0.22, 0.03, 0.4}};
  const Aabb behind{{0.0, -0.15, 0}, {0.1, 0.15, 0.12}};
  const io::PointCloud scene = Tabletop({occluder, behind});
  const auto apart = Propose(scene, false, false);
  ASSERT_EQ(apart.size(), 3u);  // the occluder and the two visible ends of the low box
  const auto p = Propose(scene, false);
  ASSERT_EQ(p.size(), 2u);
  // The low box is one proposal now: both its ends, as tall as it is.
  const ObjectProposal& low = p[0].height_m < p[1].height_m ? p[0] : p[1];
  const ObjectProposal& tall = p[0].height_m < p[1].height_m ? p[1] : p[0];
  EXPECT_NEAR(low.height_m, 0.12, 0.02);
  EXPECT_NEAR(tall.height_m, 0.4, 0.02);
  const size_t ends =
      apart[0].points.size() + apart[1].points.size() + apart[2].points.size() - tall.points.size();
  EXPECT_EQ(low.points.size(), ends);
  // Two boxes of one height with the table visible between them stay two.
  const io::PointCloud pair =
      Tabletop({{{0.0, -0.2, 0}, {0.1, -0.05, 0.12}}, {{0.0, 0.05, 0}, {0.1, 0.2, 0.12}}});
  EXPECT_EQ(Propose(pair, false).size(), 2u);
}

TEST(ObjectProposals, StackedBoxesSplitAtTheirConcaveEdge) {
  const io::PointCloud stack =
      Tabletop({{{-0.1, -0.12, 0}, {0.1, 0.12, 0.15}}, {{-0.06, -0.08, 0.15}, {0.06, 0.08, 0.27}}});
  EXPECT_EQ(Propose(stack, false).size(), 1u);
  const auto parts = Propose(stack, true);
  ASSERT_EQ(parts.size(), 2u);
  // The upper box is the higher part.
  const double top = std::max(parts[0].height_m, parts[1].height_m);
  const double low = std::min(parts[0].height_m, parts[1].height_m);
  EXPECT_NEAR(top, 0.27, 0.02);
  EXPECT_NEAR(low, 0.15, 0.02);
}

TEST(ObjectProposals, ALoneBoxStaysWholeAndBadOptionsAreErrors) {
  const io::PointCloud one = Tabletop({{{-0.1, -0.12, 0}, {0.1, 0.12, 0.15}}});
  const auto p = Propose(one, true);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0].height_m, 0.15, 0.02);
  ObjectProposalOptions o;
  o.min_part_fraction = 1;
  EXPECT_THROW(o.Check(), ConfigError);
  o = {};
  o.seed_m = o.voxel_m;
  EXPECT_THROW(o.Check(), ConfigError);
}

}  // namespace object_proposals_test
}  // namespace hsm::perception
