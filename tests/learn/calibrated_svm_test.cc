#include "hsm/learn/calibrated_svm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "learn/learn_test_data.h"

namespace hsm::learn {
namespace {

using hsm::testing::ThrowsWith;
using testdata::Data;

CalibratedSvmOptions Options() {
  CalibratedSvmOptions o;
  o.svm.c = 1;
  o.svm.gamma = 0.5;
  return o;
}

double LogLoss(const CalibratedSvm& m, const Data& d) {
  std::vector<double> p(m.k());
  double s = 0;
  for (int i = 0; i < d.x.rows; ++i) {
    m.Probabilities(d.x.Row(i), p);
    s -= std::log(std::max(p[d.y[i]], 1e-300));
  }
  return s / d.x.rows;
}

TEST(CalibratedSvm, CalibratedProbabilitiesBeatAUniformGuess) {
  // Overlapping blobs, so the probabilities have something to calibrate.
  const Data train = testdata::ThreeBlobs(60, 1.2, 1);
  const Data test = testdata::ThreeBlobs(60, 1.2, 2);
  const CalibratedSvm m = CalibratedSvm::Train(train.x, train.y, 3, Options());
  ASSERT_TRUE(m.calibrated());
  EXPECT_TRUE(m.calibration()->converged());
  EXPECT_EQ(m.calibration()->dim(), 3);  // three one-vs-one decision values
  std::vector<double> p(3);
  int correct = 0;
  for (int i = 0; i < test.x.rows; ++i) {
    m.Probabilities(test.x.Row(i), p);
    EXPECT_NEAR(p[0] + p[1] + p[2], 1.0, 1e-12);
    for (double v : p) EXPECT_TRUE(v >= 0 && v <= 1);
    EXPECT_EQ(m.Predict(test.x.Row(i)), Argmax(p));
    correct += m.Predict(test.x.Row(i)) == test.y[i];
  }
  EXPECT_GE(correct, 0.8 * test.x.rows);
  const double loss = LogLoss(m, test);
  EXPECT_LT(loss, std::log(3.0));
  EXPECT_LT(loss, 0.6);
}

TEST(CalibratedSvm, ThreadCountDoesNotChangeTheModel) {
  const Data d = testdata::ThreeBlobs(40, 1.0, 3, /*n_groups=*/4);
  CalibratedSvmOptions o = Options();
  const std::string one = CalibratedSvm::Train(d.x, d.y, 3, o).ToJson().dump();
  o.threads = 2;
  EXPECT_EQ(CalibratedSvm::Train(d.x, d.y, 3, o).ToJson().dump(), one);
  o.threads = 5;
  EXPECT_EQ(CalibratedSvm::Train(d.x, d.y, 3, o).ToJson().dump(), one);
  // Person-held-out calibration folds give another (equally deterministic) model.
  o.threads = 1;
  const std::string grouped = CalibratedSvm::Train(d.x, d.y, 3, o, d.groups).ToJson().dump();
  EXPECT_NE(grouped, one);
  o.threads = 3;
  EXPECT_EQ(CalibratedSvm::Train(d.x, d.y, 3, o, d.groups).ToJson().dump(), grouped);
}

TEST(CalibratedSvm, AbsentClassGetsNoProbability) {
  Data d = testdata::ThreeBlobs(30, 0.8, 5);
  for (int& v : d.y) v = v == 1 ? 3 : v;  // classes 0, 2, 3 of 5
  const CalibratedSvm m = CalibratedSvm::Train(d.x, d.y, 5, Options());
  std::vector<double> p(5);
  for (const auto& probe : std::vector<std::vector<double>>{{0, 0}, {3, 0}, {0, 3}, {9, 9}}) {
    m.Probabilities(probe, p);
    EXPECT_LE(p[1], 1e-17);
    EXPECT_LE(p[4], 1e-17);
    EXPECT_NEAR(p[0] + p[2] + p[3], 1.0, 1e-12);
  }
  EXPECT_EQ(m.Predict(std::vector<double>{3, 0}), 3);
}

TEST(CalibratedSvm, SingleTrainingClass) {
  const Data d = testdata::Blobs({{0, 0}}, 10, 1.0, 3);
  const CalibratedSvm m = CalibratedSvm::Train(d.x, d.y, 3, Options());
  EXPECT_EQ(m.svm().num_pairs(), 0);
  std::vector<double> p(3);
  m.Probabilities(std::vector<double>{5, -5}, p);
  EXPECT_NEAR(p[0], 1.0, 1e-15);
  EXPECT_EQ(m.Predict(std::vector<double>{5, -5}), 0);
}

TEST(CalibratedSvm, UncalibratedIsTheOneHotVote) {
  const Data d = testdata::ThreeBlobs(30, 1.0, 7);
  CalibratedSvmOptions o = Options();
  o.calibrate = false;
  const CalibratedSvm m = CalibratedSvm::Train(d.x, d.y, 4, o);
  EXPECT_FALSE(m.calibrated());
  std::vector<double> p(4);
  for (int i = 0; i < d.x.rows; ++i) {
    const int vote = m.svm().Predict(d.x.Row(i));
    m.Probabilities(d.x.Row(i), p);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(p[c], c == vote ? 1.0 : 0.0);
    EXPECT_EQ(m.Predict(d.x.Row(i)), vote);
  }
  const CalibratedSvm r = CalibratedSvm::FromJson(m.ToJson());
  EXPECT_FALSE(r.calibrated());
  EXPECT_EQ(r.ToJson().dump(), m.ToJson().dump());
}

TEST(CalibratedSvm, JsonRoundTripGivesIdenticalProbabilities) {
  const Data d = testdata::ThreeBlobs(30, 1.0, 8, 3);
  const CalibratedSvm m = CalibratedSvm::Train(d.x, d.y, 3, Options(), d.groups);
  const std::string text = m.ToJson().dump();
  const CalibratedSvm r = CalibratedSvm::FromJson(Json::parse(text));
  EXPECT_EQ(r.ToJson().dump(), text);
  std::vector<double> p(3), q(3);
  for (int i = 0; i < d.x.rows; ++i) {
    m.Probabilities(d.x.Row(i), p);
    r.Probabilities(d.x.Row(i), q);
    EXPECT_EQ(p, q);
  }
}

TEST(CalibratedSvm, FoldWithoutAClassStillCalibrates) {
  // Class 2 only in group "p0": its calibration fold's model has never seen class 2.
  Data d = testdata::ThreeBlobs(30, 0.8, 9, 3);
  for (int i = 0; i < d.x.rows; ++i)
    if (d.y[i] == 2 && d.groups[i] != "p0") d.y[i] = 0;
  const CalibratedSvm m = CalibratedSvm::Train(d.x, d.y, 3, Options(), d.groups);
  std::vector<double> p(3);
  m.Probabilities(std::vector<double>{0, 0}, p);
  EXPECT_NEAR(p[0] + p[1] + p[2], 1.0, 1e-12);
  EXPECT_GT(p[0], 0.5);
}

TEST(CalibratedSvm, Errors) {
  const Data d = testdata::ThreeBlobs(5, 1.0, 1);
  CalibratedSvmOptions o = Options();
  o.calibration_folds = 1;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { CalibratedSvm::Train(d.x, d.y, 3, o); },
                                      {"calibration_folds"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { CalibratedSvm::Train(d.x, d.y, 2, Options()); },
                                    {"label 2", "outside [0, 2)"}));
  const CalibratedSvm m = CalibratedSvm::Train(d.x, d.y, 3, Options());
  std::vector<double> p(2);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { m.Probabilities(d.x.Row(0), p); },
                                    {"2 probability slots for 3"}));
}

}  // namespace
}  // namespace hsm::learn
