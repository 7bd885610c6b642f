#include "hsm/learn/multinomial_logistic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "learn/learn_test_data.h"

namespace hsm::learn {
namespace {

using hsm::testing::ThrowsWith;

// Samples x from `draw_x`, then y from the softmax model (intercepts a, weights w).
template <typename DrawX>
void SampleModel(const std::vector<double>& a, const Matrix& w, int n, uint64_t seed, DrawX draw_x,
                 Matrix* x, std::vector<int>* y) {
  Rng rng(seed);
  const MultinomialLogistic truth(a, w);
  *x = Matrix(n, w.cols);
  y->assign(n, 0);
  std::vector<double> p(a.size());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < w.cols; ++j) (*x)(i, j) = draw_x(rng);
    truth.Predict(x->Row(i), p);
    (*y)[i] = rng.SampleIndex(p);
  }
}

double MaxAbsGradientOfFreeRows(const MultinomialLogistic& m, const Matrix& g,
                                const std::vector<int>& free_rows) {
  double mx = 0;
  for (int c : free_rows)
    for (int u = 0; u < g.cols; ++u) mx = std::max(mx, std::abs(g(c, u)));
  (void)m;
  return mx;
}

TEST(MultinomialLogistic, RecoversKnownWeightsFrom20kSamples) {
  const std::vector<double> a = {0, 0.5, -0.3};
  const Matrix w = Matrix::FromRows({{0, 0}, {1.5, -1}, {-1, 2}});
  Matrix x;
  std::vector<int> y;
  SampleModel(a, w, 20000, 7, testdata::Normal, &x, &y);
  const MultinomialLogistic m = MultinomialLogistic::Fit(x, y, 3);  // l2 = 1e-3: negligible
  EXPECT_TRUE(m.converged());
  EXPECT_LE(m.iterations(), 15);
  EXPECT_EQ(m.reference(), 0);
  EXPECT_EQ(m.intercepts()[0], 0.0);
  EXPECT_EQ(m.weights()(0, 0), 0.0);
  for (int c = 1; c < 3; ++c) {
    EXPECT_NEAR(m.intercepts()[c], a[c], 0.1) << c;
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(m.weights()(c, j), w(c, j), 0.1) << c << "," << j;
  }
  // The gradient of the penalised objective vanishes at the optimum.
  const Matrix g = LogisticObjectiveGradient(m, x, y, LogisticFitOptions{}.l2);
  EXPECT_LE(MaxAbsGradientOfFreeRows(m, g, {1, 2}), 1e-9);
  EXPECT_LE(m.max_gradient(), 1e-9);
  // The log-likelihood is the sum of log P(y_i | x_i).
  double ll = 0;
  std::vector<double> p(3);
  for (int i = 0; i < x.rows; ++i) {
    m.Predict(x.Row(i), p);
    ll += std::log(p[y[i]]);
  }
  EXPECT_NEAR(m.log_likelihood(), ll, 1e-8 * std::abs(ll));
}

TEST(MultinomialLogistic, Eq25OneInputRecoversSlopesAndThresholds) {
  // P(E = e | C) ∝ exp(w_e (C - b_e)); class 0 is the reference (w_0 = 0).
  const std::vector<double> w = {0, 2.0, -1.5}, b = {0, 0.5, -0.4};
  std::vector<double> a(3);
  Matrix wm(3, 1);
  for (int e = 0; e < 3; ++e) {
    a[e] = -w[e] * b[e];
    wm(e, 0) = w[e];
  }
  Matrix x;
  std::vector<int> y;
  SampleModel(
      a, wm, 20000, 1, [](Rng& r) { return -3 + 6 * r.Uniform01(); }, &x, &y);
  const MultinomialLogistic m = MultinomialLogistic::Fit(x, y, 3);
  EXPECT_TRUE(m.converged());
  for (int e = 1; e < 3; ++e) {
    EXPECT_NEAR(m.weights()(e, 0), w[e], 0.1) << e;
    EXPECT_NEAR(m.Eq25Threshold(e), b[e], 0.1) << e;
  }
  EXPECT_TRUE(std::isnan(m.Eq25Threshold(0)));
}

TEST(MultinomialLogistic, SeparableDataStaysFinite) {
  Matrix x(40, 1);
  std::vector<int> y(40);
  for (int i = 0; i < 40; ++i) {
    x(i, 0) = (i < 20 ? -1.0 : 1.0) * (0.5 + 0.05 * (i % 20));
    y[i] = i < 20 ? 0 : 1;
  }
  const MultinomialLogistic m = MultinomialLogistic::Fit(x, y, 2);
  EXPECT_TRUE(m.converged());
  const double w = m.weights()(1, 0);
  EXPECT_TRUE(std::isfinite(w));
  EXPECT_GT(w, 5);
  EXPECT_LT(w, 100);
  std::vector<double> p(2);
  m.Predict(std::vector<double>{1.0}, p);
  EXPECT_GT(p[1], 0.99);
  const Matrix g = LogisticObjectiveGradient(m, x, y, 1e-3);
  EXPECT_LE(MaxAbsGradientOfFreeRows(m, g, {1}), 1e-9);
  // A weaker penalty gives a steeper, still finite, slope.
  LogisticFitOptions weak;
  weak.l2 = 1e-6;
  const MultinomialLogistic steep = MultinomialLogistic::Fit(x, y, 2, weak);
  EXPECT_GT(steep.weights()(1, 0), w);
  EXPECT_TRUE(std::isfinite(steep.weights()(1, 0)));
}

TEST(MultinomialLogistic, ClassesWithoutSamplesGetNoProbability) {
  testdata::Data d = testdata::ThreeBlobs(30, 1.0, 2);
  for (int& v : d.y) v = v == 2 ? 3 : v;  // classes 0, 1, 3 of 4
  const MultinomialLogistic m = MultinomialLogistic::Fit(d.x, d.y, 4);
  EXPECT_TRUE(m.converged());
  EXPECT_EQ(m.intercepts()[2], MultinomialLogistic::kAbsentIntercept);
  std::vector<double> p(4);
  for (const auto& probe : std::vector<std::vector<double>>{{0, 0}, {3, 0}, {0, 3}, {-50, 80}}) {
    m.Predict(probe, p);
    EXPECT_LE(p[2], 5e-18);
    EXPECT_NEAR(p[0] + p[1] + p[2] + p[3], 1.0, 1e-15);
  }
  // Without class 0, the smallest class present is the reference.
  for (int& v : d.y) v = v == 0 ? 2 : v;  // classes 1, 2, 3
  const MultinomialLogistic r = MultinomialLogistic::Fit(d.x, d.y, 4);
  EXPECT_EQ(r.reference(), 1);
  EXPECT_EQ(r.intercepts()[1], 0.0);
  r.Predict(std::vector<double>{0, 0}, p);
  EXPECT_LE(p[0], 5e-18);
  EXPECT_GT(p[2], 0.5);
}

TEST(MultinomialLogistic, InterceptOnlyGivesClassFrequencies) {
  const Matrix x(10, 0);
  const std::vector<int> y = {0, 1, 1, 2, 2, 2, 2, 1, 1, 1};
  const MultinomialLogistic m = MultinomialLogistic::Fit(x, y, 3);
  EXPECT_TRUE(m.converged());
  EXPECT_EQ(m.iterations(), 0);
  std::vector<double> p(3);
  m.Predict(std::vector<double>{}, p);
  EXPECT_NEAR(p[0], 0.1, 1e-15);
  EXPECT_NEAR(p[1], 0.5, 1e-15);
  EXPECT_NEAR(p[2], 0.4, 1e-15);
}

TEST(MultinomialLogistic, SampleWeightsEqualDuplicatedRows) {
  const testdata::Data d = testdata::ThreeBlobs(20, 1.5, 4);
  std::vector<double> wts(d.x.rows, 1.0);
  Matrix dup = d.x;
  std::vector<int> ydup = d.y;
  for (int i = 0; i < d.x.rows; i += 3) {
    wts[i] = 2;
    dup.rows++;
    dup.data.insert(dup.data.end(), d.x.row(i), d.x.row(i) + d.x.cols);
    ydup.push_back(d.y[i]);
  }
  const MultinomialLogistic a = MultinomialLogistic::Fit(d.x, d.y, 3, {}, wts);
  const MultinomialLogistic b = MultinomialLogistic::Fit(dup, ydup, 3);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(a.intercepts()[c], b.intercepts()[c], 1e-8);
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(a.weights()(c, j), b.weights()(c, j), 1e-8);
  }
  EXPECT_NEAR(a.log_likelihood(), b.log_likelihood(), 1e-8);
}

TEST(MultinomialLogistic, JsonRoundTripAndDeterminism) {
  const testdata::Data d = testdata::ThreeBlobs(30, 1.2, 6);
  const MultinomialLogistic m = MultinomialLogistic::Fit(d.x, d.y, 3);
  const std::string text = m.ToJson().dump();
  EXPECT_EQ(MultinomialLogistic::Fit(d.x, d.y, 3).ToJson().dump(), text);
  const MultinomialLogistic r = MultinomialLogistic::FromJson(Json::parse(text));
  EXPECT_EQ(r.ToJson().dump(), text);
  std::vector<double> p(3), q(3);
  m.Predict(std::vector<double>{0.3, 0.4}, p);
  r.Predict(std::vector<double>{0.3, 0.4}, q);
  EXPECT_EQ(p, q);
}

TEST(MultinomialLogistic, Errors) {
  const Matrix x = Matrix::FromRows({{0}, {1}});
  const std::vector<int> y = {0, 3};
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { MultinomialLogistic::Fit(x, y, 3); }, {"row 1 has label 3"}));
  const std::vector<int> ok = {0, 1};
  LogisticFitOptions bad;
  bad.l2 = -1;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { MultinomialLogistic::Fit(x, ok, 2, bad); }, {"l2"}));
  const std::vector<double> zero = {0, 0};
  EXPECT_TRUE(ThrowsWith<DataError>([&] { MultinomialLogistic::Fit(x, ok, 2, {}, zero); },
                                    {"all sample weights are zero"}));
  const MultinomialLogistic m = MultinomialLogistic::Fit(x, ok, 2);
  std::vector<double> p(3);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { m.Predict(std::vector<double>{0}, p); },
                                    {"3 probability slots for 2"}));
}

}  // namespace
}  // namespace hsm::learn
