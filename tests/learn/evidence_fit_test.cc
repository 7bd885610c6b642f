#include "hsm/learn/evidence_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/distribution.h"
#include "hsm/core/error.h"

namespace hsm::learn {
namespace {

using hsm::testing::ThrowsWith;

// n samples of C ~ U(lo, hi), class drawn from softmax(a_c + w_c C).
void Sample(const std::vector<double>& a, const std::vector<double>& w, int n, double lo, double hi,
            uint64_t seed, std::vector<double>* c, std::vector<int>* y) {
  Rng rng(seed);
  std::vector<double> logit(a.size());
  for (int i = 0; i < n; ++i) {
    const double x = lo + (hi - lo) * rng.Uniform01();
    for (size_t g = 0; g < a.size(); ++g) logit[g] = a[g] + w[g] * x;
    NormalizeLog(logit);
    c->push_back(x);
    y->push_back(rng.SampleIndex(logit));
  }
}

TEST(FitEvidence, RecoversTheParametersOfAKnownModel) {
  // Three contexts, eq. 2.5 with w = (0, 2, -1.5) and b = (-, 0.5, -1): a = -w b = (0, -1, -1.5).
  const LabelSet labels({"a", "b", "c"});
  const auto classes = EvidenceClasses(labels, {}, {"a", "b", "c"}, false, "");
  std::vector<double> c;
  std::vector<int> y;
  Sample({0, -1, -1.5}, {0, 2, -1.5}, 40000, -3, 3, 7, &c, &y);
  const EvidenceFit fit = FitEvidence(c, y, classes, 3);
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.params.w[0], 0.0, 1e-12);  // reference class
  EXPECT_NEAR(fit.params.w[1], 2.0, 0.08);
  EXPECT_NEAR(fit.params.w[2], -1.5, 0.08);
  EXPECT_NEAR(fit.params.intercept[1], -1.0, 0.08);
  EXPECT_NEAR(fit.params.intercept[2], -1.5, 0.08);
  // The thresholds of eq. 2.5 follow: b = -a / w.
  perception::LogisticModel m(3);
  m.Set("C", fit.params);
  EXPECT_NEAR(m.sources().at("C").b[1], 0.5, 0.05);
  EXPECT_NEAR(m.sources().at("C").b[2], -1.0, 0.06);
  // The fit does not depend on C's unit: the same samples in centimetres give w / 100.
  std::vector<double> cm(c);
  for (double& v : cm) v *= 100;
  const EvidenceFit fit_cm = FitEvidence(cm, y, classes, 3);
  EXPECT_NEAR(fit_cm.params.w[1] * 100, fit.params.w[1], 1e-6);
  EXPECT_NEAR(fit_cm.params.intercept[2], fit.params.intercept[2], 1e-6);
}

TEST(FitEvidence, GroupsShareTheirMassEvenly) {
  // social vs a group of the other three: P(social | C) = sigmoid(3 (C - 0.4)).
  const LabelSet labels({"concentrating", "relaxed", "social", "neutral"});
  const auto classes =
      EvidenceClasses(labels, {{"not-social", {"concentrating", "relaxed", "neutral"}}},
                      {"not-social", "social"}, false, "");
  ASSERT_EQ(classes.size(), 2u);
  EXPECT_EQ(classes[0].contexts, (std::vector<int>{0, 1, 3}));
  std::vector<double> c;
  std::vector<int> y;
  Sample({0, -1.2}, {0, 3}, 30000, -1, 2, 3, &c, &y);
  const EvidenceFit fit = FitEvidence(c, y, classes, 4);
  perception::LogisticModel m(4);
  m.Set("H", fit.params);
  std::vector<double> p(4);
  for (double x : {-0.5, 0.4, 1.5}) {
    m.Predict("H", x, p);
    const double social = 1 / (1 + std::exp(-3 * (x - 0.4)));
    EXPECT_NEAR(p[2], social, 0.02) << x;
    EXPECT_NEAR(p[0], (1 - p[2]) / 3, 1e-12);
    EXPECT_NEAR(p[1], p[0], 1e-12);
    EXPECT_NEAR(p[3], p[0], 1e-12);
  }
}

TEST(FitEvidence, HeldOutScoreBeatsTheFrequencyBaselineAndIsCalibrated) {
  const LabelSet labels({"a", "b"});
  const auto classes = EvidenceClasses(labels, {}, {"a", "b"}, false, "");
  std::vector<double> c, ct;
  std::vector<int> y, yt;
  Sample({0, 0}, {0, 2}, 20000, -2, 2, 1, &c, &y);
  Sample({0, 0}, {0, 2}, 20000, -2, 2, 2, &ct, &yt);
  const EvidenceFit fit = FitEvidence(c, y, classes, 2);
  const EvidenceScore s = ScoreEvidence(fit.model, ct, yt, ClassFrequencies(y, 2));
  EXPECT_EQ(s.samples, 20000);
  EXPECT_GT(s.mean_log_likelihood, s.baseline_mean_log_likelihood + 0.2);
  EXPECT_NEAR(s.baseline_mean_log_likelihood, std::log(0.5), 0.01);
  EXPECT_GT(s.accuracy, 0.75);
  EXPECT_LT(s.reliability.ece, 0.02);  // a well-specified model is calibrated
  // A model that is too sure of itself (slope x 4) is not.
  const MultinomialLogistic sharp({0, 0}, Matrix::FromRows({{0}, {8}}));
  EXPECT_GT(ScoreEvidence(sharp, ct, yt, ClassFrequencies(y, 2)).reliability.ece, 0.1);
}

TEST(FitEvidence, BadInputIsAClearError) {
  const LabelSet labels({"a", "b", "c"});
  const auto classes = EvidenceClasses(labels, {}, {"a", "b"}, true, "");
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        FitEvidence(std::vector<double>{1, 2, 3}, std::vector<int>{0, 0, 0}, classes, 3);
      },
      {"all 3 samples are 'a'", "at least two classes"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        FitEvidence(std::vector<double>{1, NAN}, std::vector<int>{0, 1}, classes, 3);
      },
      {"value 1 is not finite"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { FitEvidence(std::vector<double>{}, std::vector<int>{}, classes, 3); },
      {"at least one sample"}));
  // A context no sample speaks for.
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] {
        EvidenceClasses(labels, {}, {"a", "b"}, false, "");
      },
      {"no samples say anything about c", "--group other=c", "--allow-absent"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        EvidenceClasses(labels, {}, {"a", "zzz"}, false, "s.csv:3: ");
      },
      {"s.csv:3: sample label 'zzz' is neither"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] {
        EvidenceClasses(labels, {{"g", {"a", "q"}}}, {"g"}, true, "");
      },
      {"group 'g': unknown context 'q'"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] {
        EvidenceClasses(labels, {{"g", {"a", "b"}}}, {"g", "a"}, true, "");
      },
      {"context 'a' is in both 'g' and 'a'"}));
  // Absent contexts allowed: they get the absent intercept and no slope.
  std::vector<double> c{0, 1, 2, 3};
  std::vector<int> y{0, 0, 1, 1};
  const EvidenceFit fit = FitEvidence(c, y, classes, 3);
  EXPECT_EQ(fit.params.w[2], 0.0);
  EXPECT_EQ(fit.params.intercept[2], MultinomialLogistic::kAbsentIntercept);
}

TEST(BinaryReliability, HandComputedBins) {
  BinaryReliability b(4);
  // p 0.1 (no), 0.2 (yes): bin 0, mean 0.15, frequency 0.5; p 0.9 twice (yes, yes) and exactly 1
  // (no): bin 3, mean 2.8 / 3, frequency 2 / 3.
  for (auto [p, y] : std::vector<std::pair<double, bool>>{
           {0.1, false}, {0.2, true}, {0.9, true}, {0.9, true}, {1.0, false}})
    b.Add(p, y);
  const Reliability r = b.Result();
  ASSERT_EQ(r.bins.size(), 4u);
  EXPECT_EQ(r.samples, 5);
  EXPECT_EQ(r.bins[0].count, 2);
  EXPECT_NEAR(r.bins[0].mean_confidence, 0.15, 1e-12);
  EXPECT_NEAR(r.bins[0].accuracy, 0.5, 1e-12);
  EXPECT_EQ(r.bins[3].count, 3);
  EXPECT_NEAR(r.bins[3].accuracy, 2.0 / 3, 1e-12);
  EXPECT_NEAR(r.ece, 2.0 / 5 * 0.35 + 3.0 / 5 * std::abs(2.0 / 3 - 2.8 / 3), 1e-12);
  EXPECT_NEAR(r.mce, 0.35, 1e-12);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { b.Add(1.5, true); }, {"probability 1.5"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { BinaryReliability(0); }, {"at least one bin"}));
}

TEST(TopLabelReliability, HandComputedBins) {
  // Confidences 0.95 (right), 0.95 (wrong), 0.65 (right), 0.55 (right), exactly 1.0 (right).
  const Matrix p =
      Matrix::FromRows({{0.95, 0.05}, {0.05, 0.95}, {0.35, 0.65}, {0.55, 0.45}, {1.0, 0.0}});
  const std::vector<int> y{0, 0, 1, 0, 0};
  const Reliability r = TopLabelReliability(p, y, 10);
  ASSERT_EQ(r.bins.size(), 10u);
  EXPECT_EQ(r.bins[9].count, 3);  // 0.95, 0.95, 1.0
  EXPECT_NEAR(r.bins[9].mean_confidence, (0.95 + 0.95 + 1.0) / 3, 1e-12);
  EXPECT_NEAR(r.bins[9].accuracy, 2.0 / 3, 1e-12);
  EXPECT_EQ(r.bins[6].count, 1);
  EXPECT_EQ(r.bins[5].count, 1);
  const double ece = 3.0 / 5 * std::abs(2.0 / 3 - 2.9 / 3) + 1.0 / 5 * 0.35 + 1.0 / 5 * 0.45;
  EXPECT_NEAR(r.ece, ece, 1e-12);
  EXPECT_NEAR(r.mce, 0.45, 1e-12);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { TopLabelReliability(p, std::vector<int>{0}, 10); },
                                    {"5 probability rows for 1 labels"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        TopLabelReliability(p, std::vector<int>{0, 0, 2, 0, 0}, 10);
      },
      {"label 2"}));
}

}  // namespace
}  // namespace hsm::learn
