// The camera (sensing.h) in the two-room office: who it sees, and its seeded detection draws.
#include "hsm/sim/sensing.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "hsm/sim/seeds.h"
#include "sim/sim_test_util.h"

namespace hsm::sim {
namespace {

using testing::At;
using testing::kConcentrating;
using testing::kNapping;
using testing::kPi;

grid::PlaceSet Psls(const World& w) {
  std::vector<grid::Place> p;
  for (const Psl& s : w.psls) p.push_back({s.name, s.pose, {}});
  return grid::PlaceSet::Named(std::move(p));
}

constexpr double kSod = 8.5 * 3600;

// alice at A concentrating, bob at B napping, all morning.
std::vector<PersonDay> BothThere() {
  return {At(0, kConcentrating, 8 * 3600.0, 9 * 3600.0), At(1, kNapping, 8 * 3600.0, 9 * 3600.0)};
}

int Detection(const io::PersonObservation& po) {
  const Distribution& ev = *po.evidence.at(0).dist;
  return static_cast<int>(std::max_element(ev.begin(), ev.end()) - ev.begin());
}

TEST(Sensing, SeedsMixPolicyDayAndStream) {
  const uint64_t day_seed = Mix(Mix(7, kSensingSalt + 2), 3);
  EXPECT_EQ(SensingSeed(7, Policy::kNoHistory, 3, 0), day_seed);
  EXPECT_EQ(SensingSeed(7, Policy::kNoHistory, 3, 1), Mix(day_seed, 1));
  EXPECT_EQ(SensingSeed(7, Policy::kNoHistory, 3, kDriveStream + 2), Mix(day_seed, 1002));
  EXPECT_NE(SensingSeed(7, Policy::kHsm, 3, 0), day_seed);
  EXPECT_NE(SensingSeed(7, Policy::kNoHistory, 4, 0), day_seed);
  EXPECT_NE(SensingSeed(8, Policy::kNoHistory, 3, 0), day_seed);
}

TEST(Sensing, DetectionEvidenceIsTheSensingColumnNormalised) {
  const std::vector<std::vector<double>> s = {{0.5, 0.5, 0.0}, {0.25, 0.75, 0.0}, {0, 0, 1}};
  EXPECT_EQ(DetectionEvidence(s, 0), (Distribution{0.5 / 0.75, 0.25 / 0.75, 0.0}));
  EXPECT_EQ(DetectionEvidence(s, 2), (Distribution{0.0, 0.0, 1.0}));
  const std::vector<std::vector<double>> never = {{1, 0}, {1, 0}};
  EXPECT_EQ(DetectionEvidence(never, 1), (Distribution{0.5, 0.5}));  // a zero column: uniform
}

TEST(Sensing, OnlyPslsInViewWithSomeoneThereGiveRecords) {
  const World w = testing::TwoRoomWorld();
  const grid::PlaceSet places = Psls(w);
  const Camera cam(w, places, 7, Policy::kHsm);
  const double t = 2 * 86400 + kSod;
  // In the left room facing A (3 m ahead); B is behind the wall and out of the field of view.
  const geometry::Pose2 facing_a{4, 2, kPi / 2};
  const CameraLook look = cam.Look(facing_a, BothThere(), 2, 30, t, kSod, 0);
  EXPECT_EQ(look.visible, (std::vector<grid::CellId>{0}));
  EXPECT_EQ(look.occupied, (std::vector<char>{1}));
  const io::Observation& o = look.observation;
  EXPECT_EQ(o.t, t);
  EXPECT_EQ(o.robot, "robot");
  ASSERT_TRUE(o.pose.has_value());
  EXPECT_EQ(o.pose->x, 4);
  EXPECT_EQ(o.pose->theta, kPi / 2);
  EXPECT_EQ(o.fov_rad, 1.2);
  EXPECT_EQ(o.range_m, 6.0);
  ASSERT_EQ(o.people.size(), 1u);
  EXPECT_EQ(o.people[0].id, "alice");
  EXPECT_EQ(o.people[0].x, 4.0);
  EXPECT_EQ(o.people[0].y, 5.0);
  EXPECT_EQ(*o.people[0].theta, -kPi / 2);
  EXPECT_EQ(*o.people[0].truth, "concentrating");
  ASSERT_EQ(o.people[0].evidence.size(), 1u);
  EXPECT_EQ(o.people[0].evidence[0].source, "S");
  EXPECT_EQ(*o.people[0].evidence[0].dist,
            DetectionEvidence(w.robot.sensing, Detection(o.people[0])));

  // Facing B in the right room with bob away: B is seen, empty, and nobody is reported.
  const geometry::Pose2 facing_b{15, 2, kPi / 2};
  std::vector<PersonDay> bob_away = BothThere();
  bob_away[1] = At(1, kNapping, 10 * 3600.0, 11 * 3600.0);
  const CameraLook empty = cam.Look(facing_b, bob_away, 2, 30, t, kSod, 0);
  EXPECT_EQ(empty.visible, (std::vector<grid::CellId>{1}));
  EXPECT_EQ(empty.occupied, (std::vector<char>{0}));
  EXPECT_TRUE(empty.observation.people.empty());
  EXPECT_EQ(cam.Visible(facing_b), (std::vector<grid::CellId>{1}));
  // Facing the bottom wall: nothing in view.
  const CameraLook none = cam.Look({15, 2, -kPi / 2}, BothThere(), 2, 30, t, kSod, 0);
  EXPECT_TRUE(none.visible.empty());
  EXPECT_TRUE(none.observation.people.empty());
}

TEST(Sensing, TheSameSeedGivesTheSameDrawsAndStreamsDiffer) {
  const World w = testing::TwoRoomWorld();
  const grid::PlaceSet places = Psls(w);
  const Camera cam(w, places, 7, Policy::kHsm), again(w, places, 7, Policy::kHsm);
  const geometry::Pose2 facing_a{4, 2, kPi / 2};
  const std::vector<PersonDay> people = BothThere();
  int differ = 0, wrong = 0;
  for (long tick = 0; tick < 200; ++tick) {
    const double t = 86400 + kSod + tick;
    const CameraLook a = cam.Look(facing_a, people, 1, tick, t, kSod, 0);
    const CameraLook b = again.Look(facing_a, people, 1, tick, t, kSod, 0);
    const CameraLook other = cam.Look(facing_a, people, 1, tick, t, kSod, 1);
    ASSERT_EQ(a.observation.people.size(), 1u);
    ASSERT_EQ(other.observation.people.size(), 1u);
    const int j = Detection(a.observation.people[0]);
    EXPECT_EQ(Detection(b.observation.people[0]), j);
    // The draw of person 0 at this tick: HashUniform01(stream seed, tick * 4096 + 0).
    const double u = HashUniform01(SensingSeed(7, Policy::kHsm, 1, 0), tick * 4096);
    EXPECT_EQ(j, SampleIndex(w.robot.sensing[kConcentrating], u)) << tick;
    differ += Detection(other.observation.people[0]) != j;
    wrong += j != kConcentrating;
  }
  EXPECT_GT(differ, 0);  // stream 1's draws are others
  EXPECT_GT(wrong, 5);   // about 10 % wrong detections ...
  EXPECT_LT(wrong, 45);  // ... not more
}

}  // namespace
}  // namespace hsm::sim
