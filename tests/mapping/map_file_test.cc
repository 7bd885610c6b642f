#include "hsm/mapping/map_file.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/binary_json.h"
#include "hsm/core/error.h"
#include "hsm/core/json.h"

namespace hsm::mapping {
namespace {

using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;

using Vec = std::vector<double>;

const grid::PlaceSet& Places() {
  static const grid::PlaceSet p =
      grid::PlaceSet::Named(std::vector<std::string>{"desk", "kitchen", "meeting", "hall"});
  return p;
}

// Fuses a few cells on two days and learns the historical maps from the posteriors (office
// contexts, day + week maps, commit "slot"), leaving one slot visit pending.
void Populate(ContextMapper& m) {
  const int k = m.k();
  Rng rng(99);
  Vec lik(k);
  for (double t : {0.0, 60.0, 120.0, 1000.0, 86400.0, 86460.0, 87400.0}) {
    for (CellId c : {0, 2, 3}) {
      if (c == 3 && t >= 86400) continue;  // cell 3 is seen on day 0 only
      for (double& v : lik) v = 0.05 + rng.Uniform01();
      Normalize(lik);
      const LikelihoodTerm term{1.0, lik};
      const auto post = m.Fuse(c, t, std::span<const LikelihoodTerm>(&term, 1));
      const Vec p(post.begin(), post.end());
      m.Learn(c, t, p);
    }
  }
}

void ExpectSameMaps(const ContextMapper& a, const ContextMapper& b) {
  const int k = a.k();
  ASSERT_EQ(b.k(), k);
  ASSERT_EQ(a.historical().size(), b.historical().size());
  Vec pa(k), pb(k);
  for (CellId c = 0; c < 4; ++c) {
    for (double t : {87400.0, 87460.0, 87400.0 + 600, 2 * 86400.0 + 50, 7 * 86400.0 + 30}) {
      const bool ha = a.Estimate(c, t, pa), hb = b.Estimate(c, t, pb);
      ASSERT_EQ(ha, hb) << "cell " << c << " t " << t;
      if (ha) {
        for (int e = 0; e < k; ++e) EXPECT_DOUBLE_EQ(pa[e], pb[e]) << c << " " << t << " " << e;
      }
    }
    for (size_t h = 0; h < a.historical().size(); ++h)
      for (double t : {0.0, 60.0, 1000.0, 86400.0, 87400.0}) {
        const bool ha = a.historical()[h].Prior(c, t, pa), hb = b.historical()[h].Prior(c, t, pb);
        ASSERT_EQ(ha, hb) << "map " << h << " cell " << c << " t " << t;
        if (ha) {
          EXPECT_EQ(pa, pb);
        }
      }
  }
}

class MapFileTest : public ::testing::Test {
 protected:
  std::string Write(const Json& j, const std::string& name = "maps.json") {
    const std::string path = dir_.File(name);
    WriteJsonFile(path, j, false);
    return path;
  }
  Json Sample() {
    ContextMapper m{MappingOptions{}};
    Populate(m);
    return MapsToJson(m, Places(), ReplayStats{}, "");
  }
  TempDir dir_;
};

// Day and week slot maps with hsm's rules (Dirichlet maps, prior in the transition), the thesis'
// (Bayes maps, product), and the defaults (day, week and spectral maps, model choice).
std::vector<MappingOptions> RoundTripOptions() {
  MappingOptions slots;
  slots.periodicities = ThesisPeriodicities();
  MappingOptions thesis = slots;
  thesis.historical.method = "bayes";
  thesis.fusion.periodic_mode = "product";
  return {slots, thesis, MappingOptions{}};
}

TEST_F(MapFileTest, RoundTripKeepsEstimatesAndHistoricalPriors) {
  for (const MappingOptions& o : RoundTripOptions()) {
    SCOPED_TRACE(o.historical.method + ", " + o.fusion.periodic_mode + ", " +
                 o.periodicities[0].name);
    ContextMapper m(o);
    Populate(m);
    ReplayStats stats;
    stats.records = 21;
    stats.fusions = 21;
    stats.scored = 4;
    stats.correct = 3;
    stats.log_loss = 2.0;
    stats.first_t = 0;
    stats.last_t = 87400;
    const std::string path = Write(MapsToJson(m, Places(), stats, "maps/office.yaml"));

    LoadedMaps l = ReadMapFile(path);
    EXPECT_EQ(l.options.ToJson(), m.options().ToJson());
    EXPECT_EQ(l.options.historical.method, o.historical.method);
    EXPECT_EQ(l.options.fusion.periodic_mode, o.fusion.periodic_mode);
    EXPECT_EQ(l.occupancy_yaml, "maps/office.yaml");
    ASSERT_EQ(l.places.size(), 4);
    EXPECT_EQ(l.places.Name(2), "meeting");
    EXPECT_EQ(l.stats.records, 21);
    EXPECT_EQ(l.stats.scored, 4);
    EXPECT_EQ(l.stats.correct, 3);
    EXPECT_DOUBLE_EQ(l.stats.log_loss, 2.0);
    EXPECT_EQ(l.stats.last_t, 87400);
    EXPECT_EQ(l.mapper->instant().Cells(), (std::vector<CellId>{0, 2, 3}));
    EXPECT_EQ(l.mapper->instant().state_time(0), m.instant().state_time(0));
    EXPECT_EQ(l.mapper->instant().fused_time(3), m.instant().fused_time(3));
    EXPECT_EQ(l.mapper->KnownCells(), m.KnownCells());
    ExpectSameMaps(m, *l.mapper);
    // The pending slot visit (t = 87400, week slot 97, seen on no earlier week) came along:
    // committing it gives the same priors.
    Vec p(6);
    const HistoricalMap& last = l.mapper->historical().back();
    if (!last.periodicity().options().spectral()) {
      EXPECT_FALSE(last.Prior(0, 87400, p));
    }
    m.FlushHistorical();
    l.mapper->FlushHistorical();
    ExpectSameMaps(m, *l.mapper);
    EXPECT_TRUE(last.Prior(0, 87400, p));
  }
}

TEST_F(MapFileTest, RoundTripOfGridPlaces) {
  ContextMapper m{MappingOptions{}};
  const auto grid = grid::PlaceSet::Grid(Eigen::Vector2d(1.0, -2.0), 0.5, 4, 3);
  const Vec e = {0.5, 0.1, 0.1, 0.1, 0.1, 0.1};
  const LikelihoodTerm term{1.0, e};
  m.Fuse(grid.CellOf(3, 2), 10, std::span<const LikelihoodTerm>(&term, 1));
  const LoadedMaps l = ReadMapFile(Write(MapsToJson(m, grid, ReplayStats{}, "")));
  EXPECT_EQ(l.places.kind(), grid::PlaceSet::Kind::kGrid);
  EXPECT_EQ(l.places.width(), 4);
  EXPECT_EQ(l.places.height(), 3);
  EXPECT_EQ(l.places.resolution(), 0.5);
  EXPECT_EQ(l.places.origin(), Eigen::Vector2d(1.0, -2.0));
  EXPECT_EQ(l.mapper->instant().Cells(), (std::vector<CellId>{11}));
  Vec p(6);
  ASSERT_TRUE(l.mapper->Estimate(11, 10, p));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(p[i], e[i], 1e-15);
}

TEST_F(MapFileTest, RoundTripWithTheDatasetsOwnLabels) {
  // A timeline replay uses the dataset's labels, where the default boost edges do not apply.
  MappingOptions o;
  o.labels = LabelSet({"Sleeping", "Eating", "Relax"});
  ContextMapper m(o);
  Populate(m);
  const std::string path = Write(MapsToJson(m, Places(), ReplayStats{}, ""));
  LoadedMaps l;
  ASSERT_NO_THROW(l = ReadMapFile(path));
  EXPECT_EQ(l.options.labels, o.labels);
  ExpectSameMaps(m, *l.mapper);
}

TEST_F(MapFileTest, WrongFormatIsADataError) {
  Json j = Sample();
  j["format"] = "hsm.timeline-report";
  const std::string path = Write(j);
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ReadMapFile(path); },
                            {path, "format is \"hsm.timeline-report\", expected \"hsm.maps\""}));
  j["format"] = "hsm.maps";
  j["version"] = kMapFileVersion + 1;
  const std::string v = Write(j, "v.json");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadMapFile(v); }, {v, "is not supported"}));
}

TEST_F(MapFileTest, InstantCellWithTheWrongCountIsADataError) {
  Json j = Sample();
  j["instant"]["cells"]["desk"]["p"] = {0.2, 0.2, 0.2, 0.2, 0.2};
  const std::string path = Write(j);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadMapFile(path); },
                                    {path, ": instant cell desk has 5 values, expected 6"}));
}

TEST_F(MapFileTest, HistoricalMapCountMismatchIsADataError) {
  Json j = Sample();
  j["historical"].erase(1);
  const std::string path = Write(j);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadMapFile(path); },
                                    {path, ": file has 2 historical maps, options name 3"}));
}

TEST_F(MapFileTest, UnknownPlaceIsADataError) {
  Json j = Sample();
  j["instant"]["cells"]["attic"] = j["instant"]["cells"]["desk"];
  const std::string path = Write(j);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadMapFile(path); },
                                    {path, ": map names unknown place 'attic'"}));
}

TEST_F(MapFileTest, BadOptionsAreADataError) {
  Json j = Sample();
  j["options"]["historical"]["methd"] = "bayes";
  const std::string path = Write(j);
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ReadMapFile(path); }, {path, "historical.methd: unknown key"}));
}

// With model choice (the defaults) the file carries every candidate's own state and the
// scores: fusing on after a round trip gives bit-identical posteriors, including cells only
// ever fused with unscored evidence.
TEST_F(MapFileTest, ModelChoiceStateRoundTripsExactly) {
  ContextMapper m{MappingOptions{}};
  ASSERT_EQ(m.candidates(), 6);
  Populate(m);
  const Vec empty = {0.05, 0.05, 0.05, 0.05, 0.05, 0.75};
  const LikelihoodTerm e{1.0, empty};
  m.Fuse(1, 87400, std::span<const LikelihoodTerm>(&e, 1), /*score=*/false);
  const Json j = MapsToJson(m, Places(), ReplayStats{}, "");
  ASSERT_TRUE(j.contains("model_choice"));
  EXPECT_TRUE(j["model_choice"]["cells"]["kitchen"]["scores"].is_null());
  EXPECT_EQ(j["model_choice"]["cells"]["desk"]["weights"].size(), 6u);
  LoadedMaps l = ReadMapFile(Write(j));
  for (double t : {87460.0, 87520.0, 90000.0})
    for (CellId c : {0, 1, 2, 3}) {
      const Vec lik = {0.1, 0.2, 0.3, 0.1, 0.2, 0.1};
      const LikelihoodTerm term{1.0, lik};
      const auto pa = m.Fuse(c, t, std::span<const LikelihoodTerm>(&term, 1));
      const Vec a(pa.begin(), pa.end());
      const double la = m.last_log_evidence();
      const auto pb = l.mapper->Fuse(c, t, std::span<const LikelihoodTerm>(&term, 1));
      EXPECT_EQ(a, Vec(pb.begin(), pb.end())) << "cell " << c << " t " << t;
      EXPECT_EQ(la, l.mapper->last_log_evidence());
    }
}

TEST_F(MapFileTest, ModelChoiceStateThatDisagreesWithTheOptionsIsADataError) {
  Json j = Sample();
  j["model_choice"]["candidates"][1] = "stay x2";
  std::string path = Write(j);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadMapFile(path); },
                                    {path, "candidate 1 is 'stay x2'", "'stay x10'"}));
  j = Sample();
  j.erase("model_choice");
  path = Write(j);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadMapFile(path); }, {path, "no model choice state"}));
  j = Sample();
  j["model_choice"]["cells"]["desk"]["scores"] = Vec{1.0};
  path = Write(j);
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ReadMapFile(path); }, {path, "cell desk has 1 scores for 6"}));
  j = Sample();
  j["model_choice"]["cells"]["desk"]["states"][1]["p"] = Vec{2.0, 0, 0, 0, 0, 0};
  path = Write(j);
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ReadMapFile(path); }, {path, "cell desk candidate stay x10"}));
  // Binary files can hold an infinite score; it is refused too.
  j = Sample();
  j["model_choice"]["dataset_scores"][0] = std::numeric_limits<double>::infinity();
  path = dir_.File("maps.hsmb");
  WriteBinaryJsonFile(path, j);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadMapFile(path); }, {path, "not finite"}));
}

// Files written before model choice existed have no model_choice in their options: they hold
// one model, and read back as one.
TEST_F(MapFileTest, FilesFromBeforeModelChoiceReadAsOneModel) {
  ContextMapper m{SingleModelOptions()};
  Populate(m);
  Json j = MapsToJson(m, Places(), ReplayStats{}, "");
  j["options"].erase("model_choice");
  LoadedMaps l = ReadMapFile(Write(j));
  EXPECT_EQ(l.mapper->candidates(), 1);
  ExpectSameMaps(m, *l.mapper);
}

TEST_F(MapFileTest, MissingSectionIsADataError) {
  Json j = Sample();
  j.erase("replay");
  const std::string path = Write(j);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadMapFile(path); }, {path, ": bad map file"}));
}

}  // namespace
}  // namespace hsm::mapping

namespace hsm::mapping {
namespace {

TEST(MapFileStats, LogLossSumReadsBackExactly) {
  TempDir dir;
  ContextMapper m{MappingOptions{}};
  ReplayStats s;
  s.records = s.fusions = s.scored = 3;
  s.log_loss = 49.54350870919409;  // (s / 3) * 3 != s in floating point
  const std::string path = dir.File("maps.json");
  WriteJsonFile(path, MapsToJson(m, Places(), s, ""));
  EXPECT_EQ(ReadMapFile(path).stats.log_loss, s.log_loss);
}

}  // namespace
}  // namespace hsm::mapping
