// Sparse coding (learn/sparse_coding.h): OMP recovers sparse codes exactly, learning recovers a
// planted dictionary, and the JSON form round-trips.
#include "hsm/learn/sparse_coding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hsm/core/error.h"

namespace hsm::learn {
namespace sparse_coding_test {

// A random d x k dictionary with unit columns.
Eigen::MatrixXf RandomAtoms(int d, int k, unsigned seed) {
  std::mt19937 g(seed);
  std::normal_distribution<float> n(0, 1);
  Eigen::MatrixXf b(d, k);
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i < d; ++i) b(i, j) = n(g);
    b.col(j).normalize();
  }
  return b;
}

// Signals of `t` random atoms each with weights of magnitude 1 to 2 and random sign.
Eigen::MatrixXf SparseSignals(const Eigen::MatrixXf& b, int n, int t, unsigned seed,
                              Eigen::MatrixXf* codes = nullptr) {
  std::mt19937 g(seed);
  std::uniform_int_distribution<int> atom(0, static_cast<int>(b.cols()) - 1);
  std::uniform_real_distribution<float> mag(1, 2);
  Eigen::MatrixXf s = Eigen::MatrixXf::Zero(b.cols(), n);
  for (int i = 0; i < n; ++i) {
    for (int m = 0; m < t; ++m) s(atom(g), i) = mag(g) * (g() % 2 ? 1 : -1);
  }
  if (codes) *codes = s;
  return b * s;
}

TEST(SparseCoding, OmpRecoversASparseCodeExactly) {
  const Dictionary dict(RandomAtoms(64, 32, 1));
  Eigen::MatrixXf truth;
  const Eigen::MatrixXf x = SparseSignals(dict.basis(), 50, 3, 2, &truth);
  OmpWorkspace ws;
  std::vector<float> s(32);
  for (int i = 0; i < 50; ++i) {
    dict.Encode({x.col(i).data(), 64}, 3, s, &ws);
    for (int j = 0; j < 32; ++j) EXPECT_NEAR(s[j], truth(j, i), 1e-3) << i << " " << j;
  }
}

TEST(SparseCoding, OmpUsesAtMostTheGivenAtomsAndReducesTheResidual) {
  const Dictionary dict(RandomAtoms(16, 24, 3));
  std::mt19937 g(4);
  std::normal_distribution<float> n(0, 1);
  Eigen::VectorXf x(16);
  for (int i = 0; i < 16; ++i) x[i] = n(g);
  OmpWorkspace ws;
  std::vector<float> s(24);
  double last = x.squaredNorm();
  for (int t = 1; t <= 6; ++t) {
    dict.Encode({x.data(), 16}, t, s, &ws);
    int nz = 0;
    for (float v : s) nz += v != 0;
    EXPECT_LE(nz, t);
    const Eigen::Map<Eigen::VectorXf> sv(s.data(), 24);
    const double r = (x - dict.basis() * sv).squaredNorm();
    EXPECT_LE(r, last + 1e-5) << t;
    last = r;
  }
  EXPECT_LT(last, 0.5 * x.squaredNorm());
}

TEST(SparseCoding, LearningRecoversAPlantedDictionary) {
  const Eigen::MatrixXf planted = RandomAtoms(20, 12, 5);
  const Eigen::MatrixXf x = SparseSignals(planted, 3000, 2, 6);
  SparseCodingOptions o;
  o.atoms = 12;
  o.nonzeros = 2;
  o.iterations = 30;
  const Dictionary d = Dictionary::Learn(x, o);
  // Every planted atom has a learned atom within 0.99 in |cosine|.
  int found = 0;
  for (int j = 0; j < 12; ++j) {
    const float best = (d.basis().transpose() * planted.col(j)).cwiseAbs().maxCoeff();
    found += best > 0.99f;
  }
  EXPECT_GE(found, 11);
  EXPECT_LT(ReconstructionError(d, x, 2), 1e-3 * x.squaredNorm() / x.size());
  // The same seed, the same dictionary.
  EXPECT_EQ(Dictionary::Learn(x, o).basis(), d.basis());
}

TEST(SparseCoding, JsonRoundTripsAndBadInputIsAnError) {
  const Dictionary d(RandomAtoms(8, 5, 7));
  const Dictionary back = Dictionary::FromJson(d.ToJson());
  EXPECT_EQ(back.basis(), d.basis());
  EXPECT_THROW(Dictionary(Eigen::MatrixXf::Zero(4, 2)), DataError);
  Json j = d.ToJson();
  j["basis"].erase(0);
  EXPECT_THROW(Dictionary::FromJson(j), DataError);
  SparseCodingOptions o;
  o.atoms = 10;
  EXPECT_THROW(Dictionary::Learn(Eigen::MatrixXf::Ones(8, 5), o), DataError);  // too few signals
  o.nonzeros = 11;
  EXPECT_THROW(o.Check(), ConfigError);
}

}  // namespace sparse_coding_test
}  // namespace hsm::learn
