#include "hsm/geometry/proximity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::geometry {
namespace {

const ProximityOptions kOpt{1.0, M_PI / 4};

TEST(AngularDistance, IsHowFarPjTurnsAwayFromPi) {
  // p_j at the origin facing +x; p_i straight ahead, to the left, behind.
  const Pose2 pj{0, 0, 0};
  EXPECT_NEAR(AngularDistance({2, 0, 1.0}, pj), 0.0, 1e-12);
  EXPECT_NEAR(AngularDistance({0, 2, 1.0}, pj), M_PI / 2, 1e-12);
  EXPECT_NEAR(AngularDistance({-2, 0, 1.0}, pj), M_PI, 1e-12);
  EXPECT_NEAR(AngularDistance({0, -2, 1.0}, pj), M_PI / 2, 1e-12);
  // Not symmetric (eq. 2.2): p_i's own heading does not enter.
  const Pose2 pi{0, 2, -M_PI / 2};  // facing p_j
  EXPECT_NEAR(AngularDistance(pj, pi), 0.0, 1e-12);
  EXPECT_NEAR(AngularDistance(pi, pj), M_PI / 2, 1e-12);
  // Wrapped: a heading of 2 pi - 0.1 towards a party at angle 0.1 is 0.2 away, not 2 pi - 0.2.
  EXPECT_NEAR(AngularDistance({std::cos(0.1), std::sin(0.1), 0}, {0, 0, 2 * M_PI - 0.1}), 0.2,
              1e-12);
}

TEST(Proximity, IsOneFacingEachOtherAtZeroDistanceAndSymmetric) {
  EXPECT_DOUBLE_EQ(Proximity(Pose2{0, 0, 0}, Pose2{0, 0, M_PI}, kOpt), 1.0);
  const Pose2 a{0.3, -0.2, 0.4}, b{1.4, 0.9, -2.0};
  EXPECT_DOUBLE_EQ(Proximity(a, b, kOpt), Proximity(b, a, kOpt));
  // Facing each other at sigma_d: only the distance term, exp(-1/2).
  EXPECT_NEAR(Proximity(Pose2{0, 0, 0}, Pose2{1, 0, M_PI}, kOpt), std::exp(-0.5), 1e-12);
}

TEST(Proximity, FallsWithDistanceAndWithAngleAsInFig2_1) {
  // Fig. 2-1(b): p_i at the origin facing right, p_j placed around it facing p_i.
  const Pose2 pi{0, 0, 0};
  auto at = [&](double r, double bearing) {
    const Pose2 pj{r * std::cos(bearing), r * std::sin(bearing), bearing + M_PI};
    return Proximity(pi, pj, kOpt);
  };
  double prev = 1.0;
  for (double r = 0.25; r <= 3.0; r += 0.25) {  // straight ahead: falls with distance
    EXPECT_LT(at(r, 0), prev);
    prev = at(r, 0);
  }
  prev = 1.0;
  for (double b = 0.2; b <= M_PI; b += 0.2) {  // at 1 m: falls as p_j moves off p_i's heading
    EXPECT_LT(at(1.0, b), prev);
    prev = at(1.0, b);
  }
  EXPECT_NEAR(at(1.0, M_PI / 4), std::exp(-0.5) * std::exp(-0.5), 1e-12);
  // Symmetric left / right of the heading, and in [0, 1] everywhere.
  EXPECT_NEAR(at(1.3, 0.7), at(1.3, -0.7), 1e-12);
  for (double x = -3; x <= 3; x += 0.5)
    for (double y = -3; y <= 3; y += 0.5)
      for (double th = 0; th < 2 * M_PI; th += 0.7) {
        const double p = Proximity(pi, Pose2{x, y, th}, kOpt);
        EXPECT_GE(p, 0.0);
        EXPECT_LE(p, 1.0);
      }
  // Back to back at 1 m: both angular terms at pi.
  EXPECT_LT(Proximity(Pose2{0, 0, M_PI}, Pose2{1, 0, 0}, kOpt), 1e-3);
}

TEST(Proximity, DegenerateFormUsesOnlyThePersonsHeading) {
  const Pose2 user{0, 0, 0};
  // Eq. 2.4: an object ahead at 1 m; turning the user away lowers it, the object has no heading.
  EXPECT_NEAR(ProximityToUnoriented(user, {1, 0}, kOpt), std::exp(-0.5), 1e-12);
  EXPECT_NEAR(ProximityToUnoriented(Pose2{0, 0, M_PI / 4}, {1, 0}, kOpt), std::exp(-1.0), 1e-12);
  EXPECT_NEAR(ProximityToUnoriented(user, {0, 0}, kOpt), 1.0, 1e-12);
  // The Party form picks eq. 2.3, 2.4 or the distance term alone.
  const Party a{0, 0, 0.0}, b{1, 0, M_PI}, obj{1, 0, std::nullopt}, obj2{0, 1, std::nullopt};
  EXPECT_DOUBLE_EQ(Proximity(a, b, kOpt), Proximity(Pose2{0, 0, 0}, Pose2{1, 0, M_PI}, kOpt));
  EXPECT_DOUBLE_EQ(Proximity(a, obj, kOpt), ProximityToUnoriented(Pose2{0, 0, 0}, {1, 0}, kOpt));
  EXPECT_DOUBLE_EQ(Proximity(obj, a, kOpt), Proximity(a, obj, kOpt));
  EXPECT_NEAR(Proximity(obj, obj2, kOpt), std::exp(-0.5 * 2), 1e-12);
}

TEST(MeanProximity, AveragesEachPartysBestPartner) {
  EXPECT_EQ(MeanProximity(std::vector<Party>{}, kOpt), 0.0);
  EXPECT_EQ(MeanProximity(std::vector<Party>{{0, 0, 0.0}}, kOpt), 0.0);
  // A facing pair at 1 m and a third person 10 m away: (e^-1/2 + e^-1/2 + ~0) / 3.
  std::vector<Party> p{{0, 0, 0.0}, {1, 0, M_PI}, {10, 10, 0.0}};
  EXPECT_NEAR(MeanProximity(p, kOpt), 2 * std::exp(-0.5) / 3, 1e-9);
  // Eq. 2.14 takes the max partner, not the mean: a second far partner does not lower it.
  p.push_back({20, -20, 1.0});
  EXPECT_NEAR(MeanProximity(p, kOpt), 2 * std::exp(-0.5) / 4, 1e-9);
}

TEST(ProximityOptions, RejectsNonPositiveScales) {
  EXPECT_TRUE(hsm::testing::ThrowsWith<ConfigError>(
      [] {
        ProximityOptions{0.0, 1.0}.Check();
      },
      {"sigma_d_m"}));
  EXPECT_TRUE(hsm::testing::ThrowsWith<ConfigError>(
      [] {
        ProximityOptions{1.0, NAN}.Check();
      },
      {"sigma_a_rad"}));
  EXPECT_NO_THROW(ProximityOptions{}.Check());
}

}  // namespace
}  // namespace hsm::geometry
