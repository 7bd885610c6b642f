#include "hsm/mapping/replay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/grid/places.h"

namespace hsm::mapping {
namespace {

using hsm::testing::ExpectNear;

using hsm::testing::ThrowsWith;
using Vec = std::vector<double>;

// K = 3 labels, no periodicities, no temporal term: a fusion's posterior is then the product of
// its evidence terms alone, which the tests can compute by hand.
MappingOptions Plain() {
  MappingOptions o;
  o.labels = LabelSet({"a", "b", "c"});
  o.periodicities.clear();
  o.fusion.temporal_weight = 0.0;
  return o;
}

Vec Get(const ContextMapper& m, CellId c) {
  const double* p = m.instant().Get(c);
  return p ? Vec(p, p + m.k()) : Vec();
}

io::Observation PlaceRecord(double t, const std::string& place, long line) {
  io::Observation o;
  o.t = t;
  o.place = place;
  o.line = line;
  return o;
}

TEST(Replayer, PlaceRecordFusesItsDistributionsAndScoresTheTruth) {
  ContextMapper m(Plain());
  const grid::PlaceSet places = grid::PlaceSet::Named(std::vector<std::string>{"desk", "sofa"});
  Replayer r(&m, &places, nullptr);
  io::Observation o = PlaceRecord(0, "sofa", 1);
  o.evidence.push_back({"S", Vec{0.5, 0.3, 0.2}, std::nullopt});
  o.evidence.push_back({"H", Vec{0.2, 0.6, 0.2}, std::nullopt});
  o.truth = "b";
  r.Apply(o, "log.jsonl");
  // (0.5 * 0.2, 0.3 * 0.6, 0.2 * 0.2) = (0.10, 0.18, 0.04) / 0.32.
  ExpectNear(Get(m, 1), {0.10 / 0.32, 0.18 / 0.32, 0.04 / 0.32});
  EXPECT_FALSE(m.instant().Has(0));
  EXPECT_EQ(r.stats().records, 1);
  EXPECT_EQ(r.stats().fusions, 1);
  EXPECT_EQ(r.stats().scored, 1);
  EXPECT_EQ(r.stats().correct, 1);  // argmax b
  EXPECT_NEAR(r.stats().log_loss, -std::log(0.18 / 0.32), 1e-12);
}

TEST(Replayer, ScalarEvidenceGoesThroughTheLogisticModel) {
  MappingOptions o = Plain();
  o.logistic = perception::LogisticModel(3);
  o.logistic.Set("H", {{2.0, 0.0, -2.0}, {0.5, 0.5, 0.5}});
  ContextMapper m(o);
  const grid::PlaceSet places = grid::PlaceSet::Named(std::vector<std::string>{"desk"});
  Replayer r(&m, &places, nullptr);
  io::Observation rec = PlaceRecord(0, "desk", 1);
  rec.evidence.push_back({"H", std::nullopt, 1.0});
  r.Apply(rec, "log.jsonl");
  // Eq. 2.5 at C = 1: softmax(2 * 0.5, 0, -2 * 0.5) = softmax(1, 0, -1).
  const double z = std::exp(1.0) + 1.0 + std::exp(-1.0);
  ExpectNear(Get(m, 0), {std::exp(1.0) / z, 1.0 / z, std::exp(-1.0) / z});
}

TEST(Replayer, ScalarEvidenceWithoutAModelNamesTheLineAndSource) {
  ContextMapper m(Plain());
  const grid::PlaceSet places = grid::PlaceSet::Named(std::vector<std::string>{"desk"});
  Replayer r(&m, &places, nullptr);
  io::Observation rec = PlaceRecord(0, "desk", 7);
  rec.evidence.push_back({"H", std::nullopt, 1.0});
  EXPECT_TRUE(ThrowsWith<DataError>([&] { r.Apply(rec, "log.jsonl"); }, {"log.jsonl:7: ", "'H'"}));
}

TEST(Replayer, UnknownPlaceAndTimeGoingBackwardsNameTheLine) {
  ContextMapper m(Plain());
  const grid::PlaceSet places = grid::PlaceSet::Named(std::vector<std::string>{"desk"});
  Replayer r(&m, &places, nullptr);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { r.Apply(PlaceRecord(0, "attic", 3), "log.jsonl"); },
                                    {"log.jsonl:3: ", "unknown place 'attic'"}));
  r.Apply(PlaceRecord(60, "desk", 4), "log.jsonl");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { r.Apply(PlaceRecord(30, "desk", 5), "log.jsonl"); },
                                    {"log.jsonl:5: ", "goes backwards"}));
}

TEST(Replayer, HistoricalMapsLearnFromTheEvidenceWhenConfigured) {
  MappingOptions o = Plain();
  o.periodicities = {{"day", kSecondsPerDay, 900.0, 0.0}};
  o.historical.method = "dirichlet";
  o.historical.commit = "observation";
  o.historical.prior_count = 1.0;
  o.historical_update_from = "evidence";
  ContextMapper m(o);
  const grid::PlaceSet places = grid::PlaceSet::Named(std::vector<std::string>{"desk"});
  Replayer r(&m, &places, nullptr);
  io::Observation rec = PlaceRecord(0, "desk", 1);
  rec.evidence.push_back({"S", Vec{0.5, 0.25, 0.25}, std::nullopt});
  r.Apply(rec, "log.jsonl");
  // Counts (0.5, 0.25, 0.25) + alpha0 1 each = (1.5, 1.25, 1.25) / 4.
  Vec prior(3);
  ASSERT_TRUE(m.historical()[0].Prior(0, 0, prior));
  ExpectNear(prior, {1.5 / 4, 1.25 / 4, 1.25 / 4}, 1e-6);
}

// A 10 m x 10 m room at 1 m cells with a wall at x = 5 m from y = 0 to 8 m (open above).
grid::OccupancyGrid RoomWithWall() {
  std::vector<int8_t> cells(100, grid::OccupancyGrid::kFree);
  for (int iy = 0; iy < 8; ++iy) cells[iy * 10 + 5] = grid::OccupancyGrid::kOccupied;
  return grid::OccupancyGrid(10, 10, 1.0, geometry::Pose2{0, 0, 0}, cells);
}

// A camera record at t = 0, line 1, from (1.5, 1.5) facing +x.
io::Observation CameraRecord(double fov_rad, double range_m) {
  io::Observation rec;
  rec.t = 0;
  rec.line = 1;
  rec.pose = geometry::Pose2{1.5, 1.5, 0.0};
  rec.fov_rad = fov_rad;
  rec.range_m = range_m;
  return rec;
}

TEST(Replayer, CameraRecordSpreadsAPersonsEvidenceOverTheNearbyRegion) {
  MappingOptions o = Plain();
  o.observation.nearby_radius_m = 1.0;
  ContextMapper m(o);
  const grid::OccupancyGrid occ = RoomWithWall();
  const grid::PlaceSet places = grid::PlaceSet::Grid(occ, 1.0);
  Replayer r(&m, &places, &occ);
  io::Observation rec = CameraRecord(2 * M_PI, 20);
  io::PersonObservation p;
  p.x = 2.5;
  p.y = 2.5;
  p.evidence.push_back({"S", Vec{0.6, 0.3, 0.1}, std::nullopt});
  p.truth = "a";
  rec.people.push_back(p);
  r.Apply(rec, "log.jsonl");
  // NR(2.5, 2.5, 1 m): the cell itself and its four neighbours (centres 1 m away); diagonal
  // neighbours are 1.41 m away.
  const std::vector<CellId> expected = {places.CellOf(2, 1), places.CellOf(1, 2),
                                        places.CellOf(2, 2), places.CellOf(3, 2),
                                        places.CellOf(2, 3)};
  EXPECT_EQ(m.instant().Cells(), expected);
  for (CellId c : expected) ExpectNear(Get(m, c), {0.6, 0.3, 0.1});
  EXPECT_EQ(r.stats().fusions, 5);
  EXPECT_EQ(r.stats().scored, 5);
}

TEST(Replayer, EmptyVisibleCellsGetTheEmptyCellLikelihoodBehindNoWall) {
  MappingOptions o = Plain();
  o.observation.empty_cell = Vec{0.1, 0.1, 0.8};
  ContextMapper m(o);
  const grid::OccupancyGrid occ = RoomWithWall();
  const grid::PlaceSet places = grid::PlaceSet::Grid(occ, 1.0);
  Replayer r(&m, &places, &occ);
  io::Observation rec = CameraRecord(M_PI / 2, 6.0);  // facing +x, towards the wall
  r.Apply(rec, "log.jsonl");
  // Cells in front within 6 m and +-45 degrees get (0.1, 0.1, 0.8); the camera's own cell is
  // in view too. Nothing beyond the wall (x >= 5 m, in range but hidden) nor behind the camera
  // is touched.
  const std::vector<CellId> seen = m.instant().Cells();
  ASSERT_FALSE(seen.empty());
  for (CellId c : seen) {
    ExpectNear(Get(m, c), {0.1, 0.1, 0.8});
    EXPECT_LT(places.Ix(c), 5);
    EXPECT_GE(places.Ix(c), 1);
  }
  EXPECT_TRUE(m.instant().Has(places.CellOf(4, 1)));   // 3 m straight ahead
  EXPECT_FALSE(m.instant().Has(places.CellOf(6, 1)));  // 5 m ahead, behind the wall
  EXPECT_FALSE(m.instant().Has(places.CellOf(1, 4)));  // 90 degrees to the left
  EXPECT_FALSE(m.instant().Has(places.CellOf(0, 1)));  // behind
}

TEST(Replayer, CameraRecordWithoutAMapIsAnError) {
  ContextMapper m(Plain());
  const grid::PlaceSet places = grid::PlaceSet::Named(std::vector<std::string>{"desk"});
  Replayer r(&m, &places, nullptr);
  io::Observation rec;
  rec.line = 2;
  rec.pose = geometry::Pose2{0, 0, 0};
  rec.fov_rad = 1;
  rec.range_m = 1;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { r.Apply(rec, "log.jsonl"); },
                                    {"log.jsonl:2: ", "occupancy map"}));
}

TEST(SimulatedClassifier, DiagonalRowAndSampledColumn) {
  SimulatedClassifier c = SimulatedClassifier::Diagonal(3, 0.8);
  EXPECT_DOUBLE_EQ(c.confusion[0][0], 0.8);
  EXPECT_DOUBLE_EQ(c.confusion[0][1], 0.1);
  Rng rng(1);
  Vec out(3);
  c.Likelihood(2, rng, out);  // row mode: C[2][.]
  ExpectNear(out, {0.1, 0.1, 0.8});
  // Sampled mode with an asymmetric matrix: the likelihood is a column C[.][j], normalised.
  c.confusion = {{0.7, 0.2, 0.1}, {0.1, 0.6, 0.3}, {0.0, 0.5, 0.5}};
  c.mode = SimulatedClassifier::Mode::kSampled;
  int seen_columns = 0;
  for (int i = 0; i < 50; ++i) {
    c.Likelihood(0, rng, out);
    const Vec col0 = {0.7 / 0.8, 0.1 / 0.8, 0.0}, col1 = {0.2 / 1.3, 0.6 / 1.3, 0.5 / 1.3},
              col2 = {0.1 / 0.9, 0.3 / 0.9, 0.5 / 0.9};
    auto is = [&](const Vec& v) {
      for (int e = 0; e < 3; ++e)
        if (std::abs(out[e] - v[e]) > 1e-12) return false;
      return true;
    };
    EXPECT_TRUE(is(col0) || is(col1) || is(col2));
    seen_columns += is(col0) ? 1 : 0;
  }
  EXPECT_GT(seen_columns, 25);  // j = 0 with probability 0.7
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { SimulatedClassifier::Diagonal(3, 1.5); }, {"1.5"}));
}

TEST(ReplayTimeline, SkipsNoneAndExcludedMinutesAndUsesLocations) {
  io::Timeline tl;
  tl.dir = "tl";
  tl.activity_names = {"None", "work", "rest"};
  tl.location_names = {"office", "home"};
  tl.none_activity = 0;
  tl.activity = {0, 1, 1, 2, 2, 0};
  tl.location = {1, 0, 0, 1, 1, 1};
  io::LabelMapping lm{LabelSet({"busy", "idle"}), {-1, 0, -1}};  // rest excluded
  MappingOptions o = Plain();
  o.labels = lm.to;
  ContextMapper m(o);
  const grid::PlaceSet places = grid::PlaceSet::Named(tl.location_names);
  Replayer r(&m, &places, nullptr);
  ReplayTimeline(tl, &lm, SimulatedClassifier::Diagonal(2, 0.9), 1, &r, false);
  EXPECT_EQ(r.stats().records, 2);  // minutes 1 and 2 only
  EXPECT_EQ(r.stats().scored, 2);
  EXPECT_EQ(r.stats().correct, 2);
  EXPECT_TRUE(m.instant().Has(0));
  EXPECT_FALSE(m.instant().Has(1));
  EXPECT_DOUBLE_EQ(m.instant().fused_time(0), 120.0);
}

}  // namespace
}  // namespace hsm::mapping
