// Spectral historical maps (periodicity kind "spectral"): rhythms found from the data.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/mapping/historical_map.h"

namespace hsm::mapping {
namespace {

using hsm::testing::ThrowsWith;

constexpr double kHour = 3600.0;

class SpectralMapTest : public ::testing::Test {
 protected:
  SpectralMapTest() : labels_({"a", "b", "c"}), transition_(TransitionOptions{}, labels_) {}

  static PeriodicityOptions Spectral() {
    PeriodicityOptions p;
    p.name = "rhythms";
    p.kind = "spectral";
    p.period_s = 2 * kSecondsPerWeek;
    p.slot_s = 900;
    return p;
  }
  HistoricalMap Map(const PeriodicityOptions& p = Spectral(), const std::string& commit = "slot") {
    HistoricalOptions o;
    o.commit = commit;
    return HistoricalMap(Periodicity(p), 3, o, &transition_);
  }
  // One estimate per 15 minutes for `days` days from `from_s`: context a with probability
  // 0.9 while in_a(t), else context b with 0.9.
  static void Learn(HistoricalMap* m, CellId cell, double days,
                    const std::function<bool(double)>& in_a, double from_s = 0) {
    for (double t = from_s; t < from_s + days * kSecondsPerDay; t += 900) {
      const bool a = in_a(t);
      m->Update(cell, t, std::vector<double>{a ? 0.9 : 0.05, a ? 0.05 : 0.9, 0.05});
    }
    m->FlushAll();
  }
  static std::function<bool(double)> Square(double period_s, double duty = 0.5) {
    return [=](double t) { return std::fmod(t, period_s) < duty * period_s; };
  }

  LabelSet labels_;
  TransitionModel transition_;
};

TEST_F(SpectralMapTest, PlantedPeriodsAreFoundWithinTwoPercent) {
  HistoricalMap m = Map();
  Learn(&m, 0, 28, Square(84 * kHour));  // a 3.5-day rhythm
  Learn(&m, 1, 28, Square(8 * kHour));   // 8-hour shifts
  Learn(&m, 2, 28, Square(30 * kHour));  // between two harmonics of two weeks (33.6 h, 30.5 h)
  const double want[] = {84, 8, 30};
  for (CellId c = 0; c < 3; ++c) {
    const auto peaks = m.Peaks(&c, 3);
    ASSERT_FALSE(peaks.empty());
    EXPECT_NEAR(peaks[0].period_s / kHour, want[c], 0.02 * want[c]) << "cell " << c;
    EXPECT_GT(peaks[0].share, 0.5) << "cell " << c;  // a square wave's fundamental: 81 %
  }
  // Over the whole map the three fundamentals lead.
  const auto all = m.Peaks(nullptr, 3);
  ASSERT_EQ(all.size(), 3u);
  std::vector<double> found;
  for (const auto& p : all) found.push_back(p.period_s / kHour);
  std::sort(found.begin(), found.end());
  EXPECT_NEAR(found[0], 8, 0.16);
  EXPECT_NEAR(found[1], 30, 0.6);
  EXPECT_NEAR(found[2], 84, 1.68);
}

TEST_F(SpectralMapTest, PriorFollowsTheRhythmAndChoosesComponents) {
  HistoricalMap m = Map();
  Learn(&m, 0, 21, Square(84 * kHour));
  EXPECT_GE(m.SpectralOrder(0), 1);
  std::vector<double> p(3);
  // Week 4: 21 h into a 3.5-day cycle (its first half), and two days later (its second half),
  // at the same time of day, which a day map could not tell apart.
  const double t1 = 6 * 84 * kHour + 21 * kHour, t2 = t1 + 2 * kSecondsPerDay;
  ASSERT_TRUE(m.Prior(0, t1, p));
  EXPECT_GT(p[0], 0.7);
  EXPECT_NEAR(p[0] + p[1] + p[2], 1, 1e-12);
  ASSERT_TRUE(m.Prior(0, t2, p));
  EXPECT_GT(p[1], 0.7);
}

TEST_F(SpectralMapTest, NoRhythmChoosesNoComponents) {
  HistoricalMap m = Map();
  Rng rng(7);
  for (double t = 0; t < 21 * kSecondsPerDay; t += 900) {
    std::vector<double> e(3, 0.0);
    e[rng.SampleIndex(std::vector<double>{0.5, 0.3, 0.2})] = 1.0;
    m.Update(4, t, e);
  }
  m.FlushAll();
  EXPECT_EQ(m.SpectralOrder(4), 0);
  std::vector<double> p(3);
  ASSERT_TRUE(m.Prior(4, 123456, p));
  EXPECT_NEAR(p[0], 0.5, 0.03);
  EXPECT_NEAR(p[1], 0.3, 0.03);
  EXPECT_EQ(m.SpectralOrder(5), -1);
  EXPECT_FALSE(m.Prior(5, 0, p));
}

TEST_F(SpectralMapTest, MergeAddsTheSums) {
  HistoricalMap a = Map(), b = Map(), both = Map();
  Learn(&a, 0, 14, Square(84 * kHour));
  Learn(&b, 0, 14, Square(84 * kHour), 14 * kSecondsPerDay);
  Learn(&both, 0, 28, Square(84 * kHour));
  a.Merge(b);
  const CellId c = 0;
  const auto pm = a.Peaks(&c, 4), pb = both.Peaks(&c, 4);
  ASSERT_EQ(pm.size(), pb.size());
  for (size_t i = 0; i < pm.size(); ++i) {
    EXPECT_NEAR(pm[i].period_s, pb[i].period_s, 1e-3 * pb[i].period_s);
    EXPECT_NEAR(pm[i].share, pb[i].share, 1e-4);
  }
  HistoricalMap day(Periodicity::Day(900), 3, HistoricalOptions{}, &transition_);
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { a.Merge(day); }, {"cannot merge"}));
}

TEST_F(SpectralMapTest, JsonRoundTripIsExactAndChecked) {
  HistoricalMap m = Map();
  Learn(&m, 3, 5, Square(8 * kHour));
  m.Update(3, 5 * kSecondsPerDay, std::vector<double>{0.2, 0.3, 0.5});  // pending
  auto name = [](CellId c) {  // (not "c" + to_string: GCC 12 warns falsely, -Wstringop-overflow)
    std::string s = std::to_string(c);
    s.insert(s.begin(), 'c');
    return s;
  };
  auto id = [](const std::string& n) { return std::stoi(n.substr(1)); };
  for (bool packed : {false, true}) {
    const Json j = m.ToJson(name, packed);
    HistoricalMap r = Map();
    r.FromJson(j, id, "maps.json");
    EXPECT_EQ(r.ToJson(name, packed), j);
    std::vector<double> p(3), q(3);
    ASSERT_TRUE(r.Prior(3, 1e5, p));
    ASSERT_TRUE(m.Prior(3, 1e5, q));
    EXPECT_EQ(p, q);
  }
  Json j = m.ToJson(name);
  Json bad = j;
  bad["cells"]["c3"] = std::vector<float>{1, 2, 3};
  HistoricalMap r = Map();
  EXPECT_TRUE(ThrowsWith<DataError>([&] { r.FromJson(bad, id, "maps.json"); },
                                    {"maps.json: cell c3 has 3 values, not"}));
  bad = j;
  bad["cells"]["c3"][0] = -1.0;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { Map().FromJson(bad, id, "maps.json"); },
                                    {"negative sample count"}));
  PeriodicityOptions other = Spectral();
  other.shortest_s = 12 * kHour;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { Map(other).FromJson(j, id, "maps.json"); },
                                    {"does not match the configured periodicity"}));
  HistoricalMap day(Periodicity::Day(900), 3, HistoricalOptions{}, &transition_);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { day.FromJson(j, id, "maps.json"); },
                                    {"does not match the configured periodicity"}));
}

TEST_F(SpectralMapTest, MemoryIsTheBlockAndTheComponents) {
  // F = 2 weeks / 6 h = 56 harmonics; 1 + 2F + K (1 + 2F) + 5 floats with K = 3; the
  // components: per context a mean and 4 x (harmonic, complex amplitude).
  const HistoricalMap m = Map();
  const double bytes = (1 + 112 + 3 * 113 + 5) * 4 + 3 * (8 + 4 * (4 + 16));
  EXPECT_GE(m.BytesPerObservedCell(), bytes);
  EXPECT_LT(m.BytesPerObservedCell(), bytes + 256);
}

TEST(SpectralOptions, Checks) {
  PeriodicityOptions p;
  p.name = "r";
  p.kind = "fourier";
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { p.Check(); }, {"kind must be slots or spectral"}));
  p.kind = "spectral";
  p.period_s = 2 * kSecondsPerWeek;
  EXPECT_NO_THROW(p.Check());
  EXPECT_EQ(p.harmonics(), 56);
  p.shortest_s = 1000;  // below 2 slots of 900 s
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { p.Check(); }, {"shortest_s must be in [2 slot_s"}));
  p.shortest_s = 6 * kHour;
  p.max_components = 17;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { p.Check(); }, {"max_components must be in"}));
  p.max_components = 4;
  p.order_window_s = 10;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { p.Check(); }, {"order_window_s"}));
}

}  // namespace
}  // namespace hsm::mapping
