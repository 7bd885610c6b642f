#include "hsm/learn/svm.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <sstream>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "learn/learn_test_data.h"

namespace hsm::learn {
namespace {

using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;
using testdata::Data;

// XOR: four clusters at (+-1, +-1), label 1 where x * y > 0.
Data Xor(int per_cluster, uint64_t seed) {
  Rng rng(seed);
  Data d;
  d.x = Matrix(4 * per_cluster, 2);
  int row = 0;
  for (int i = 0; i < per_cluster; ++i)
    for (int q = 0; q < 4; ++q, ++row) {
      const double cx = q & 1 ? 1 : -1, cy = q & 2 ? 1 : -1;
      d.x(row, 0) = cx + 0.2 * testdata::Normal(rng);
      d.x(row, 1) = cy + 0.2 * testdata::Normal(rng);
      d.y.push_back(cx * cy > 0 ? 1 : 0);
    }
  return d;
}

double Accuracy(const SvmModel& m, const Data& d) {
  int correct = 0;
  for (int i = 0; i < d.x.rows; ++i) correct += m.Predict(d.x.Row(i)) == d.y[i];
  return static_cast<double>(correct) / d.x.rows;
}

TEST(SvmModel, XorReachesFullTrainingAccuracy) {
  const Data d = Xor(25, 3);
  SvmOptions o;
  o.c = 10;
  o.gamma = 1;
  const SvmModel m = SvmModel::Train(d.x, d.y, o);
  EXPECT_EQ(m.classes(), (std::vector<int>{0, 1}));
  EXPECT_EQ(m.num_pairs(), 1);
  EXPECT_EQ(Accuracy(m, d), 1.0);
  // The decision value's sign is the vote: positive for the first class of the pair (0).
  std::vector<double> v(1);
  EXPECT_EQ(m.DecisionValues(std::vector<double>{1, -1}, v), 0);
  EXPECT_GT(v[0], 0);
  EXPECT_EQ(m.DecisionValues(std::vector<double>{1, 1}, v), 1);
  EXPECT_LT(v[0], 0);
}

TEST(SvmModel, ThreeBlobsGeneraliseToHeldOutData) {
  const Data train = testdata::ThreeBlobs(100, 0.6, 1);
  const Data test = testdata::ThreeBlobs(100, 0.6, 2);
  SvmOptions o;
  o.c = 1;
  o.gamma = 0.5;
  const SvmModel m = SvmModel::Train(train.x, train.y, o);
  EXPECT_EQ(m.num_classes(), 3);
  EXPECT_EQ(m.num_pairs(), 3);
  EXPECT_GE(Accuracy(m, test), 0.95);
  int l = 0;
  for (int n : m.n_sv()) l += n;
  EXPECT_EQ(l, m.num_support_vectors());
  EXPECT_EQ(m.sv_coef().rows, 2);
}

TEST(SvmModel, JsonRoundTripGivesIdenticalDecisionValues) {
  const Data train = testdata::ThreeBlobs(40, 0.8, 5);
  const SvmModel m = SvmModel::Train(train.x, train.y, SvmOptions{});
  const std::string text = m.ToJson().dump();
  const SvmModel r = SvmModel::FromJson(Json::parse(text));
  EXPECT_EQ(r.ToJson().dump(), text);
  const Data test = testdata::ThreeBlobs(20, 1.5, 6);
  std::vector<double> a(3), b(3);
  for (int i = 0; i < test.x.rows; ++i) {
    EXPECT_EQ(m.DecisionValues(test.x.Row(i), a), r.DecisionValues(test.x.Row(i), b));
    EXPECT_EQ(a, b);
  }
}

TEST(SvmModel, TrainingTwiceGivesIdenticalJson) {
  const Data d = testdata::ThreeBlobs(50, 1.0, 9);
  SvmOptions o;
  o.c = 10;
  o.gamma = 0.3;
  EXPECT_EQ(SvmModel::Train(d.x, d.y, o).ToJson().dump(),
            SvmModel::Train(d.x, d.y, o).ToJson().dump());
}

// The rows stably sorted by label, as SvmModel::Train passes them to libsvm.
std::vector<int> SortedOrder(const std::vector<int>& y) {
  std::vector<int> order(y.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return y[a] < y[b]; });
  return order;
}

TEST(SvmModel, DecisionValuesMatchLibsvmTrainedThroughItsCApi) {
  // Labels interleaved (2, 0, 1, ...): libsvm on the sorted rows has label order 0, 1, 2.
  Data d = testdata::Blobs({{0, 0, 0}, {2, 0, 1}, {0, 2, -1}}, 30, 1.0, 11);
  for (int& v : d.y) v = (v + 2) % 3;
  SvmOptions o;
  o.c = 3;
  o.gamma = 0.4;
  const SvmModel m = SvmModel::Train(d.x, d.y, o);

  const std::vector<int> order = SortedOrder(d.y);
  const int n = d.x.rows, dim = d.x.cols;
  std::vector<svm_node> nodes(static_cast<size_t>(n) * (dim + 1));
  std::vector<svm_node*> rows(n);
  std::vector<double> labels(n);
  for (int r = 0; r < n; ++r) {
    rows[r] = &nodes[static_cast<size_t>(r) * (dim + 1)];
    ToSvmNodes(d.x.Row(order[r]), rows[r]);
    labels[r] = d.y[order[r]];
  }
  svm_problem prob{n, labels.data(), rows.data()};
  svm_parameter param{};
  param.svm_type = C_SVC;
  param.kernel_type = RBF;
  param.gamma = o.gamma;
  param.C = o.c;
  param.eps = o.eps;
  param.cache_size = o.cache_mb;
  param.shrinking = 1;
  ASSERT_EQ(svm_check_parameter(&prob, &param), nullptr);
  svm_model* ref = svm_train(&prob, &param);
  ASSERT_EQ(ref->nr_class, 3);
  EXPECT_EQ(ref->label[0], 0);
  EXPECT_EQ(ref->label[2], 2);
  EXPECT_EQ(ref->l, m.num_support_vectors());
  for (int p = 0; p < 3; ++p) EXPECT_EQ(ref->rho[p], m.rho()[p]);

  const Data test = testdata::Blobs({{0, 0, 0}, {2, 0, 1}, {0, 2, -1}}, 10, 2.0, 12);
  std::vector<double> ours(3), theirs(3);
  std::vector<svm_node> q(dim + 1);
  for (int i = 0; i < test.x.rows; ++i) {
    ToSvmNodes(test.x.Row(i), q.data());
    const int vote = static_cast<int>(svm_predict_values(ref, q.data(), theirs.data()));
    EXPECT_EQ(m.DecisionValues(test.x.Row(i), ours), vote);
    EXPECT_EQ(ours, theirs);  // bit-identical
  }
  svm_free_and_destroy_model(&ref);
}

TEST(SvmModel, AbsentClassesAndSingleClass) {
  Data d = testdata::ThreeBlobs(20, 0.5, 4);
  for (int& v : d.y) v *= 2;  // classes 0, 2, 4 of a 5-class label set
  const SvmModel m = SvmModel::Train(d.x, d.y, SvmOptions{});
  EXPECT_EQ(m.classes(), (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(m.Predict(std::vector<double>{3, 0}), 2);
  EXPECT_EQ(m.Predict(std::vector<double>{0, 3}), 4);

  const Matrix x = Matrix::FromRows({{0, 1}, {2, 3}});
  const std::vector<int> y = {3, 3};
  const SvmModel one = SvmModel::Train(x, y, SvmOptions{});
  EXPECT_EQ(one.classes(), (std::vector<int>{3}));
  EXPECT_EQ(one.num_pairs(), 0);
  EXPECT_EQ(one.Predict(std::vector<double>{5, 5}), 3);
  const SvmModel back = SvmModel::FromJson(one.ToJson());
  EXPECT_EQ(back.Predict(std::vector<double>{-5, 5}), 3);
}

TEST(SvmModel, CopiesAndMovesOwnTheirData) {
  const Data d = testdata::ThreeBlobs(20, 0.7, 8);
  const std::vector<double> probe = {1.2, 0.9};
  std::vector<double> want(3), got(3);
  SvmModel copy, moved;
  {
    SvmModel m = SvmModel::Train(d.x, d.y, SvmOptions{});
    m.DecisionValues(probe, want);
    copy = m;
    SvmModel tmp(m);
    moved = std::move(tmp);
  }  // m and tmp are gone
  copy.DecisionValues(probe, got);
  EXPECT_EQ(got, want);
  SvmModel moved2(std::move(moved));
  moved2.DecisionValues(probe, got);
  EXPECT_EQ(got, want);
}

TEST(SvmModel, Errors) {
  const Matrix x = Matrix::FromRows({{0, 1}, {2, 3}});
  const std::vector<int> y = {0, 1};
  SvmOptions bad;
  bad.gamma = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { SvmModel::Train(x, y, bad); }, {"gamma"}));
  const std::vector<int> y1 = {0};
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { SvmModel::Train(x, y1, SvmOptions{}); }, {"2 rows but 1"}));
  const std::vector<int> yneg = {0, -1};
  EXPECT_TRUE(ThrowsWith<DataError>([&] { SvmModel::Train(x, yneg, SvmOptions{}); }, {"negative"}));
  const SvmModel m = SvmModel::Train(x, y, SvmOptions{});
  EXPECT_TRUE(ThrowsWith<DataError>([&] { m.Predict(std::vector<double>{1}); },
                                    {"1 features", "expects 2"}));
  EXPECT_TRUE(
      ThrowsWith<DataError>([] { SvmModel().Predict(std::vector<double>{1}); }, {"not trained"}));
  Json j = m.ToJson();
  j["rho"] = {1.0, 2.0};
  EXPECT_TRUE(ThrowsWith<DataError>([&] { SvmModel::FromJson(j); }, {"rho needs 1"}));
}

TEST(WriteLibsvmProblem, ExactTextSortedByLabel) {
  TempDir dir;
  const Matrix x = Matrix::FromRows({{0.1, 0}, {-2.5, 1e-300}, {1.0 / 3, 7}});
  const std::vector<int> y = {2, 0, 2};
  const std::string path = dir.File("p.txt");
  WriteLibsvmProblem(path, x, y);
  EXPECT_EQ(ReadTextFile(path),
            "0 1:-2.5 2:1e-300\n"
            "2 1:0.10000000000000001 2:0\n"
            "2 1:0.33333333333333331 2:7\n");
}

// svm-train (Debian libsvm-tools) on the written problem builds the same model: rho and the
// coefficients are saved with %.17g (exact), the support vectors with %.8g. Debian's svm-train
// parses -c and -g as single-precision floats (-g 0.7 trains with 0.69999998807907104), so the
// options here are exactly representable as floats.
TEST(WriteLibsvmProblem, SvmTrainBuildsTheSameModel) {
  if (std::system("command -v svm-train > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "svm-train not installed (Debian package libsvm-tools)";
  TempDir dir;
  const Data d = testdata::ThreeBlobs(30, 0.9, 21);
  SvmOptions o;
  o.c = 2.5;
  o.gamma = 0.625;
  o.eps = 0.0009765625;
  const SvmModel m = SvmModel::Train(d.x, d.y, o);
  WriteLibsvmProblem(dir.File("train.txt"), d.x, d.y);
  const std::string cmd = "svm-train -q -s 0 -t 2 -c 2.5 -g 0.625 -e 0.0009765625 -h 1 -m 200 " +
                          dir.File("train.txt") + " " + dir.File("model.txt");
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  svm_model* ref = svm_load_model(dir.File("model.txt").c_str());
  ASSERT_NE(ref, nullptr);
  ASSERT_EQ(ref->nr_class, 3);
  ASSERT_EQ(ref->l, m.num_support_vectors());
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(ref->label[c], c);
    EXPECT_EQ(ref->nSV[c], m.n_sv()[c]);
  }
  for (int p = 0; p < 3; ++p) EXPECT_EQ(ref->rho[p], m.rho()[p]);
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < ref->l; ++i) EXPECT_EQ(ref->sv_coef[k][i], m.sv_coef()(k, i));
  for (int i = 0; i < ref->l; ++i)
    for (const svm_node* p = ref->SV[i]; p->index != -1; ++p)
      EXPECT_NEAR(p->value, m.support_vectors()(i, p->index - 1), 1e-7);
  svm_free_and_destroy_model(&ref);
}

}  // namespace
}  // namespace hsm::learn
