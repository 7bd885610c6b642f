#include "hsm/mapping/transition.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/distribution.h"
#include "hsm/core/error.h"

namespace hsm::mapping {
namespace {

using hsm::testing::ThrowsWith;

LabelSet Numbered(int k) {
  std::vector<std::string> n;
  for (int i = 0; i < k; ++i) {
    std::string name = "l";  // (not "l" + to_string: GCC 12 warns -Wrestrict falsely)
    name += std::to_string(i);
    n.push_back(name);
  }
  return LabelSet(n);
}

TransitionOptions NoBoost(double p = 0.9) {
  TransitionOptions o;
  o.stay_probability = p;
  o.boost = 0;
  return o;
}

// The dense matrix D[e][f] = T(e | f) written out from eq. 2.16 and the boost rule, independently
// of TransitionModel: ((e == f ? p : (1-p)/(K-1)) + eps [f -> e boosted]) / (1 + eps outdeg(f)).
std::vector<std::vector<double>> DenseMatrix(int k, double p, double eps,
                                             const std::vector<std::pair<int, int>>& edges) {
  const double u = (1 - p) / (k - 1);
  std::vector<std::vector<double>> d(k, std::vector<double>(k));
  std::vector<double> outdeg(k, 0);
  for (auto [f, e] : edges) outdeg[f] += 1;
  for (int e = 0; e < k; ++e)
    for (int f = 0; f < k; ++f) {
      double v = e == f ? p : u;
      for (auto [ef, ee] : edges)
        if (ef == f && ee == e) v += eps;
      d[e][f] = v / (1 + eps * outdeg[f]);
    }
  return d;
}

std::vector<double> Multiply(const std::vector<std::vector<double>>& d,
                             const std::vector<double>& x) {
  std::vector<double> y(x.size(), 0.0);
  for (size_t e = 0; e < x.size(); ++e)
    for (size_t f = 0; f < x.size(); ++f) y[e] += d[e][f] * x[f];
  return y;
}

std::vector<double> RandomDistribution(Rng& rng, int k) {
  std::vector<double> v(k);
  for (double& x : v) x = rng.Uniform01() + 1e-3;
  Normalize(v);
  return v;
}

TEST(TransitionModel, Equation2_16WithoutBoosts) {
  const TransitionModel t(NoBoost(0.9), LabelSet::OfficeContexts());
  ASSERT_EQ(t.k(), 6);
  for (int f = 0; f < 6; ++f) {
    double row = 0;
    for (int e = 0; e < 6; ++e) {
      // p = 0.9 on the diagonal, (1 - 0.9) / 5 = 0.02 elsewhere.
      EXPECT_NEAR(t.Prob(e, f), e == f ? 0.9 : 0.02, 1e-15) << e << " " << f;
      row += t.Prob(e, f);
    }
    EXPECT_NEAR(row, 1.0, 1e-15);
  }
}

TEST(TransitionModel, Equation2_16ForThreeLabels) {
  const TransitionModel t(NoBoost(0.7), LabelSet({"a", "b", "c"}));
  EXPECT_NEAR(t.Prob(1, 1), 0.7, 1e-15);
  EXPECT_NEAR(t.Prob(0, 1), 0.15, 1e-15);
  EXPECT_NEAR(t.Prob(2, 1), 0.15, 1e-15);
}

TEST(TransitionModel, BoostedEdgesAreRenormalised) {
  TransitionOptions o;  // p = 0.9, eps = 0.05, concentrating -> tired -> relaxed
  const LabelSet office = LabelSet::OfficeContexts();
  const TransitionModel t(o, office);
  const int conc = 0, tired = 1, relaxed = 2, napping = 3;
  // Row concentrating: (0.9 | 0.02 + 0.05 | 0.02 ...) / 1.05.
  EXPECT_NEAR(t.Prob(conc, conc), 0.9 / 1.05, 1e-15);
  EXPECT_NEAR(t.Prob(tired, conc), 0.07 / 1.05, 1e-15);
  EXPECT_NEAR(t.Prob(relaxed, conc), 0.02 / 1.05, 1e-15);
  EXPECT_NEAR(t.Prob(napping, conc), 0.02 / 1.05, 1e-15);
  // Row tired: boost to relaxed.
  EXPECT_NEAR(t.Prob(tired, tired), 0.9 / 1.05, 1e-15);
  EXPECT_NEAR(t.Prob(relaxed, tired), 0.07 / 1.05, 1e-15);
  EXPECT_NEAR(t.Prob(conc, tired), 0.02 / 1.05, 1e-15);
  // Row relaxed has no boosted edge: unchanged.
  EXPECT_NEAR(t.Prob(relaxed, relaxed), 0.9, 1e-15);
  EXPECT_NEAR(t.Prob(conc, relaxed), 0.02, 1e-15);
  EXPECT_NEAR(t.Prob(tired, relaxed), 0.02, 1e-15);
  EXPECT_NEAR(t.Prob(conc, conc), 0.857142857142857, 1e-14);
  EXPECT_NEAR(t.Prob(tired, conc), 0.0666666666666667, 1e-14);
  for (int f = 0; f < 6; ++f) {
    double row = 0;
    for (int e = 0; e < 6; ++e) row += t.Prob(e, f);
    EXPECT_NEAR(row, 1.0, 1e-15) << office.name(f);
  }
}

TEST(TransitionModel, TwoBoostsLeavingOneRow) {
  TransitionOptions o;
  o.boost = 0.1;
  o.boost_edges = {{"a", "b"}, {"a", "c"}};
  o.edges_from_config = true;
  const TransitionModel t(o, LabelSet({"a", "b", "c", "d"}));
  // Row a: (0.9, 0.1/3 + 0.1, 0.1/3 + 0.1, 0.1/3) / 1.2.
  EXPECT_NEAR(t.Prob(0, 0), 0.9 / 1.2, 1e-15);
  EXPECT_NEAR(t.Prob(1, 0), (0.1 / 3 + 0.1) / 1.2, 1e-15);
  EXPECT_NEAR(t.Prob(2, 0), (0.1 / 3 + 0.1) / 1.2, 1e-15);
  EXPECT_NEAR(t.Prob(3, 0), (0.1 / 3) / 1.2, 1e-15);
  EXPECT_NEAR(t.Prob(1, 1), 0.9, 1e-15);
}

TEST(TransitionModel, PredictEqualsTheDenseProductWithBoosts) {
  TransitionOptions o;
  o.stay_probability = 0.8;
  o.boost = 0.05;
  const TransitionModel t(o, LabelSet::OfficeContexts());
  const auto d = DenseMatrix(6, 0.8, 0.05, {{0, 1}, {1, 2}});
  Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> x = RandomDistribution(rng, 6);
    const std::vector<double> want = Multiply(d, x);
    std::vector<double> got(6);
    t.Predict(x, got);
    for (int e = 0; e < 6; ++e) EXPECT_NEAR(got[e], want[e], 1e-15);
    std::vector<double> alias = x;  // out may alias in
    t.Predict(alias, alias);
    for (int e = 0; e < 6; ++e) EXPECT_NEAR(alias[e], want[e], 1e-15);
  }
}

TEST(TransitionModel, PredictEqualsTheDenseProductForTwelveLabels) {
  // The default edges name office contexts, absent here: skipped silently.
  const TransitionModel t(TransitionOptions{}, Numbered(12));
  const auto d = DenseMatrix(12, 0.9, 0.0, {});
  Rng rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> x = RandomDistribution(rng, 12);
    const std::vector<double> want = Multiply(d, x);
    std::vector<double> got(12);
    t.Predict(x, got);
    for (int e = 0; e < 12; ++e) EXPECT_NEAR(got[e], want[e], 1e-15);
  }
  EXPECT_NEAR(t.Prob(1, 0), 0.1 / 11, 1e-15);
}

TEST(TransitionModel, PredictWorksForMoreThan64Labels) {
  const TransitionModel t(NoBoost(0.5), Numbered(70));
  std::vector<double> x(70, 0.0), y(70);
  x[3] = 1;
  t.Predict(x, y);
  EXPECT_NEAR(y[3], 0.5, 1e-15);
  EXPECT_NEAR(y[0], 0.5 / 69, 1e-15);
}

TEST(TransitionModel, PredictStepsEqualsRepeatedSingleSteps) {
  TransitionOptions boosted;
  boosted.boost = 0.2;
  const TransitionModel with(boosted, LabelSet::OfficeContexts());
  const TransitionModel without(NoBoost(0.7), LabelSet::OfficeContexts());
  Rng rng(13);
  for (const TransitionModel* t : {&with, &without}) {
    for (long long n : {1LL, 2LL, 5LL, 37LL}) {
      const std::vector<double> x = RandomDistribution(rng, 6);
      std::vector<double> step = x, got(6);
      for (long long i = 0; i < n; ++i) t->Predict(step, step);
      t->PredictSteps(x, got, n);
      for (int e = 0; e < 6; ++e) EXPECT_NEAR(got[e], step[e], 1e-13) << n;
    }
  }
}

TEST(TransitionModel, PredictStepsByPowersEqualsIterationAtEveryBitPattern) {
  // The boosted model composes T^(2^j) for n >= 8: check every n up to 600 (all bit patterns
  // below 2^9 and the switch from iteration to powers) and the converged shortcut, also with
  // p = 1, where relaxed absorbs and the chain never mixes.
  for (double p : {0.9, 0.5, 1.0}) {
    TransitionOptions o;
    o.stay_probability = p;
    o.boost = 0.1;
    const TransitionModel t(o, LabelSet::OfficeContexts());
    Rng rng(29);
    const std::vector<double> x = RandomDistribution(rng, 6);
    std::vector<double> step = x, got(6);
    for (long long n = 1; n <= 600; ++n) {
      t.Predict(step, step);
      t.PredictSteps(x, got, n);
      for (int e = 0; e < 6; ++e) ASSERT_NEAR(got[e], step[e], 1e-13) << "p " << p << " n " << n;
    }
    for (int i = 0; i < 20000; ++i) t.Predict(step, step);
    t.PredictSteps(x, got, 20600);
    for (int e = 0; e < 6; ++e) EXPECT_NEAR(got[e], step[e], 1e-12) << "p " << p;
  }
}

TEST(TransitionModel, PredictStepsClosedFormByHand) {
  // K = 3, p = 0.9: T = 0.85 I + 0.05 11^T, T^2 x = 0.7225 x + 0.2775 / 3.
  const TransitionModel t(NoBoost(0.9), LabelSet({"a", "b", "c"}));
  const std::vector<double> x = {0.6, 0.3, 0.1};
  std::vector<double> y(3);
  t.PredictSteps(x, y, 2);
  EXPECT_NEAR(y[0], 0.7225 * 0.6 + 0.0925, 1e-15);
  EXPECT_NEAR(y[1], 0.7225 * 0.3 + 0.0925, 1e-15);
  EXPECT_NEAR(y[2], 0.7225 * 0.1 + 0.0925, 1e-15);
}

TEST(TransitionModel, PredictStepsZeroOrNegativeCopies) {
  const TransitionModel t(TransitionOptions{}, LabelSet::OfficeContexts());
  const std::vector<double> x = {0.5, 0.1, 0.1, 0.1, 0.1, 0.1};
  std::vector<double> y(6);
  t.PredictSteps(x, y, 0);
  EXPECT_EQ(y, x);
  t.PredictSteps(x, y, -3);
  EXPECT_EQ(y, x);
}

TEST(TransitionModel, ManyStepsConvergeToUniformWithoutBoosts) {
  const TransitionModel t(NoBoost(0.9), Numbered(12));
  std::vector<double> x(12, 0.0), y(12);
  x[0] = 1;
  t.PredictSteps(x, y, 100000);
  for (double v : y) EXPECT_NEAR(v, 1.0 / 12, 1e-15);
  // After 10 steps: 0.9 - 0.1/11 = lambda; lambda^10 + (1 - lambda^10) / 12.
  const double lambda = 0.9 - 0.1 / 11;
  t.PredictSteps(x, y, 10);
  EXPECT_NEAR(y[0], std::pow(lambda, 10) + (1 - std::pow(lambda, 10)) / 12, 1e-15);
}

TEST(TransitionModel, ManyStepsWithBoostsReachTheStationaryDistribution) {
  TransitionOptions o;
  o.boost = 0.2;
  const TransitionModel t(o, LabelSet::OfficeContexts());
  std::vector<double> x(6, 0.0), y(6), z(6);
  x[5] = 1;
  t.PredictSteps(x, y, 1000000);  // stops early once converged
  t.Predict(y, z);
  double s = 0;
  for (int e = 0; e < 6; ++e) {
    EXPECT_NEAR(z[e], y[e], 1e-14);
    s += y[e];
  }
  EXPECT_NEAR(s, 1.0, 1e-14);
  // The boosts push mass along concentrating -> tired -> relaxed: relaxed gets the most.
  EXPECT_EQ(Argmax(y), 2);
  EXPECT_GT(y[2], 1.0 / 6);
}

TEST(TransitionModel, SingleLabelStays) {
  const TransitionModel t(TransitionOptions{}, LabelSet({"only"}));
  EXPECT_EQ(t.Prob(0, 0), 1.0);
  std::vector<double> x = {1.0}, y(1);
  t.PredictSteps(x, y, 5);
  EXPECT_EQ(y[0], 1.0);
}

TEST(TransitionModel, ConfiguredEdgeWithAnUnknownLabelIsAConfigError) {
  TransitionOptions o;
  o.boost_edges = {{"concentrating", "flying"}};
  o.edges_from_config = true;
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] { TransitionModel(o, LabelSet::OfficeContexts()); },
      {"transition.boost_edges: edge concentrating -> flying names a label that is not in"}));
}

TEST(TransitionModel, DefaultEdgesAreSkippedForOtherLabelSets) {
  const TransitionModel t(TransitionOptions{}, LabelSet({"concentrating", "b", "c"}));
  // "tired" and "relaxed" are absent: no boosts at all.
  EXPECT_NEAR(t.Prob(0, 0), 0.9, 1e-15);
  EXPECT_NEAR(t.Prob(1, 0), 0.05, 1e-15);
}

TEST(TransitionModel, SelfLoopIsAConfigError) {
  TransitionOptions o;
  o.boost_edges = {{"tired", "tired"}};
  o.edges_from_config = true;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { TransitionModel(o, LabelSet::OfficeContexts()); },
                                      {"tired -> tired is a self loop"}));
}

TEST(TransitionOptions, RangeChecks) {
  TransitionOptions o;
  o.stay_probability = 1.5;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); },
                                      {"transition.stay_probability must be in [0, 1], got 1.5"}));
  o.stay_probability = 0.9;
  o.boost = -0.1;
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { o.Check(); }, {"transition.boost must be >= 0, got -0.1"}));
}

}  // namespace
}  // namespace hsm::mapping
