// The subclass linear SVM (learn/linear_svm.h): what subclasses buy, probabilities, JSON.
#include "hsm/learn/linear_svm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "hsm/core/error.h"

namespace hsm::learn {
namespace {

// Two classes in four clusters, XOR-like: class 0 around (+-2, 0), class 1 around (0, +-2).
// No single line separates the classes; one line per cluster (subclass) does.
struct Xor {
  std::vector<std::vector<float>> x;
  std::vector<int> sub, cls;
};
Xor MakeXor(int per_cluster) {
  Xor d;
  const double cx[4] = {2, -2, 0, 0}, cy[4] = {0, 0, 2, -2};
  for (int c = 0; c < 4; ++c)
    for (int i = 0; i < per_cluster; ++i) {
      const double a = 0.3 * std::sin(1.7 * i + c), b = 0.3 * std::cos(2.3 * i + c);
      d.x.push_back({static_cast<float>(cx[c] + a), static_cast<float>(cy[c] + b)});
      d.sub.push_back(c);
      d.cls.push_back(c < 2 ? 0 : 1);
    }
  return d;
}

double Accuracy(const LinearSvm& m, const Xor& d) {
  int ok = 0;
  for (size_t i = 0; i < d.x.size(); ++i) ok += m.Predict(d.x[i]) == d.cls[i];
  return static_cast<double>(ok) / d.x.size();
}

TEST(LinearSvm, SubclassesSeparateWhatOneLinePerClassCannot) {
  const Xor d = MakeXor(40);
  const std::vector<int> class_of = {0, 0, 1, 1};
  LinearSvmOptions o;
  o.c = 10;
  const LinearSvm sub = LinearSvm::Train(d.x, d.sub, class_of, 2, o);
  EXPECT_EQ(sub.subclasses(), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(Accuracy(sub, d), 1.0);
  // One class per context: one line cannot split the cross.
  const std::vector<int> identity = {0, 1};
  const LinearSvm flat = LinearSvm::Train(d.x, d.cls, identity, 2, o);
  EXPECT_LT(Accuracy(flat, d), 0.8);
  // Both of liblinear's solvers find it.
  o.solver = "dual";
  EXPECT_EQ(Accuracy(LinearSvm::Train(d.x, d.sub, class_of, 2, o), d), 1.0);
  o.solver = "newton";
  EXPECT_THROW(o.Check(), ConfigError);
  // The winning subclass is the sample's cluster.
  EXPECT_EQ(sub.PredictSubclass(std::vector<float>{-2.1f, 0.1f}), 1);
  EXPECT_EQ(sub.PredictSubclass(std::vector<float>{0.1f, 1.9f}), 2);
}

TEST(LinearSvm, ProbabilitiesAreCalibratedSoftmaxOfClassScores) {
  const Xor d = MakeXor(30);
  const std::vector<int> class_of = {0, 0, 1, 1, 2};  // class 2 has no subclass in the data
  const LinearSvm m = LinearSvm::Train(d.x, d.sub, class_of, 3, {});
  EXPECT_GT(m.temperature(), 0);
  std::vector<double> p(3);
  for (size_t i = 0; i < d.x.size(); i += 7) {
    m.Probabilities(d.x[i], p);
    EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-12);
    EXPECT_EQ(p[2], 0.0);  // never seen
    EXPECT_EQ(std::max_element(p.begin(), p.end()) - p.begin(), m.Predict(d.x[i]));
  }
  // At the clusters' centres the model is confident, and right.
  m.Probabilities(std::vector<float>{-2, 0}, p);
  EXPECT_GT(p[0], 0.9);
  m.Probabilities(std::vector<float>{0, 2}, p);
  EXPECT_GT(p[1], 0.9);
}

TEST(LinearSvm, JsonRoundTripAndDeterminism) {
  const Xor d = MakeXor(20);
  const std::vector<int> class_of = {0, 0, 1, 1};
  const LinearSvm a = LinearSvm::Train(d.x, d.sub, class_of, 2, {});
  const LinearSvm b = LinearSvm::Train(d.x, d.sub, class_of, 2, {});
  EXPECT_EQ(a.ToJson().dump(), b.ToJson().dump());
  const LinearSvm c = LinearSvm::FromJson(Json::parse(a.ToJson().dump()));
  std::vector<double> pa(2), pc(2);
  for (const auto& x : d.x) {
    a.Probabilities(x, pa);
    c.Probabilities(x, pc);
    EXPECT_EQ(pa, pc);
  }
  // The Matrix overload trains the same model.
  Matrix m(static_cast<int>(d.x.size()), 2);
  for (size_t i = 0; i < d.x.size(); ++i)
    for (int j = 0; j < 2; ++j) m(static_cast<int>(i), j) = d.x[i][j];
  EXPECT_EQ(LinearSvm::Train(m, d.sub, class_of, 2, {}).ToJson().dump(), a.ToJson().dump());
  Json bad = a.ToJson();
  bad["weights"][0].erase(0);
  EXPECT_THROW(LinearSvm::FromJson(bad), DataError);
}

TEST(LinearSvm, OneSubclassAndBadInput) {
  const std::vector<std::vector<float>> x = {{1, 2}, {3, 4}};
  const std::vector<int> one = {0, 0}, class_of = {1};
  const LinearSvm m = LinearSvm::Train(x, one, class_of, 2, {});
  EXPECT_EQ(m.Predict(x[0]), 1);
  const std::vector<int> bad_sub = {0, 5};
  EXPECT_THROW(LinearSvm::Train(x, bad_sub, class_of, 2, {}), DataError);
  const std::vector<std::vector<float>> nan = {{1, NAN}, {3, 4}};
  const std::vector<int> two = {0, 1}, cls2 = {0, 1};
  EXPECT_THROW(LinearSvm::Train(nan, two, cls2, 2, {}), DataError);
  LinearSvmOptions o;
  o.c = 0;
  EXPECT_THROW(LinearSvm::Train(x, two, cls2, 2, o), ConfigError);
  EXPECT_THROW(m.Predict(std::vector<float>{1, 2, 3}), DataError);
}

}  // namespace
}  // namespace hsm::learn
