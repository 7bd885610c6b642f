#include "hsm/learn/sparse_coding.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/learn/cross_validation.h"

namespace hsm::learn {

void SparseCodingOptions::Check() const {
  if (atoms < 1) throw ConfigError("sparse coding: atoms must be >= 1");
  if (nonzeros < 1 || nonzeros > atoms) {
    throw ConfigError("sparse coding: nonzeros must be in [1, atoms]");
  }
  if (iterations < 1) throw ConfigError("sparse coding: iterations must be >= 1");
  if (max_samples < atoms) throw ConfigError("sparse coding: max_samples must be >= atoms");
}

Json SparseCodingOptions::ToJson() const {
  return {{"atoms", atoms},
          {"nonzeros", nonzeros},
          {"iterations", iterations},
          {"max_samples", max_samples},
          {"seed", seed}};
}

SparseCodingOptions SparseCodingOptions::FromJson(const Json& j) {
  SparseCodingOptions o;
  o.atoms = j.value("atoms", o.atoms);
  o.nonzeros = j.value("nonzeros", o.nonzeros);
  o.iterations = j.value("iterations", o.iterations);
  o.max_samples = j.value("max_samples", o.max_samples);
  o.seed = j.value("seed", o.seed);
  o.Check();
  return o;
}

Dictionary::Dictionary(Eigen::MatrixXf atoms) : Dictionary(std::move(atoms), true) {}

// A stored dictionary keeps its values (normalising again would move them by rounding); its
// atoms must be of unit length already.
Dictionary::Dictionary(Eigen::MatrixXf atoms, bool normalise) : b_(std::move(atoms)) {
  if (b_.rows() < 1 || b_.cols() < 1) throw DataError("dictionary: no atoms");
  if (!b_.allFinite()) throw DataError("dictionary: non-finite atom values");
  for (Eigen::Index j = 0; j < b_.cols(); ++j) {
    const float n = b_.col(j).norm();
    if (!(n > 0)) throw DataError("dictionary: atom " + std::to_string(j) + " is zero");
    if (normalise) {
      b_.col(j) /= n;
    } else if (std::abs(n - 1) > 1e-3f) {
      throw DataError("dictionary: atom " + std::to_string(j) + " is not of unit length");
    }
  }
  gram_ = b_.transpose() * b_;
}

void Dictionary::Encode(std::span<const float> x, int nonzeros, std::span<float> s,
                        OmpWorkspace* ws) const {
  if (static_cast<int>(x.size()) != dim() || static_cast<int>(s.size()) != atoms()) {
    throw DataError("dictionary: signal or code of the wrong size");
  }
  const Eigen::Map<const Eigen::VectorXf> xv(x.data(), dim());
  Eigen::VectorXf btx = b_.transpose() * xv;
  EncodeCorrelations(btx.data(), nonzeros, s.data(), ws);
}

// Batch OMP (Rubinstein et al. 2008, algorithm 1) on alpha0 = B^T x.
void Dictionary::EncodeCorrelations(const float* btx, int nonzeros, float* s,
                                    OmpWorkspace* ws) const {
  const int k = atoms();
  const int t_max = std::min(nonzeros, k);
  OmpWorkspace& w = *ws;
  w.alpha0 = Eigen::Map<const Eigen::VectorXf>(btx, k);
  w.alpha = w.alpha0;
  if (w.l.rows() < t_max) w.l.resize(t_max, t_max);
  w.chosen.clear();
  std::fill(s, s + k, 0.0f);
  const float tol = 1e-6f * std::max(w.alpha0.cwiseAbs().maxCoeff(), 1e-30f);
  for (int n = 0; n < t_max; ++n) {
    int best = -1;
    float best_v = tol;
    for (int j = 0; j < k; ++j) {
      const float v = std::abs(w.alpha[j]);
      if (v > best_v && std::find(w.chosen.begin(), w.chosen.end(), j) == w.chosen.end()) {
        best_v = v;
        best = j;
      }
    }
    if (best < 0) break;
    if (n == 0) {
      w.l(0, 0) = 1;
    } else {
      // w = L^-1 G[chosen, best] (forward substitution), then the new row of L.
      w.w.resize(n);
      for (int i = 0; i < n; ++i) {
        float v = gram_(w.chosen[i], best);
        for (int m = 0; m < i; ++m) v -= w.l(i, m) * w.w[m];
        w.w[i] = v / w.l(i, i);
      }
      const float d = 1.0f - w.w.squaredNorm();
      if (d <= 1e-6f) break;  // the atom is (nearly) a combination of the chosen ones
      for (int m = 0; m < n; ++m) w.l(n, m) = w.w[m];
      w.l(n, n) = std::sqrt(d);
    }
    w.chosen.push_back(best);
    const int c = n + 1;
    // gamma = (L L^T)^-1 alpha0[chosen].
    w.gamma.resize(c);
    for (int i = 0; i < c; ++i) {
      float v = w.alpha0[w.chosen[i]];
      for (int m = 0; m < i; ++m) v -= w.l(i, m) * w.gamma[m];
      w.gamma[i] = v / w.l(i, i);
    }
    for (int i = c - 1; i >= 0; --i) {
      float v = w.gamma[i];
      for (int m = i + 1; m < c; ++m) v -= w.l(m, i) * w.gamma[m];
      w.gamma[i] = v / w.l(i, i);
    }
    if (n + 1 == t_max) break;
    // alpha = alpha0 - G[:, chosen] gamma.
    w.alpha = w.alpha0;
    for (int i = 0; i < c; ++i) w.alpha -= gram_.col(w.chosen[i]) * w.gamma[i];
  }
  for (size_t i = 0; i < w.chosen.size(); ++i) s[w.chosen[i]] = w.gamma[static_cast<int>(i)];
}

namespace {

// Codes every column of x (k x n result, dense).
Eigen::MatrixXf EncodeAll(const Dictionary& b, const Eigen::MatrixXf& x, int nonzeros) {
  const Eigen::MatrixXf btx = b.basis().transpose() * x;
  Eigen::MatrixXf s(b.atoms(), x.cols());
  OmpWorkspace ws;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    b.EncodeCorrelations(btx.col(i).data(), nonzeros, s.col(i).data(), &ws);
  }
  return s;
}

}  // namespace

Dictionary Dictionary::Learn(const Eigen::MatrixXf& x_all, const SparseCodingOptions& o) {
  o.Check();
  if (!x_all.allFinite()) throw DataError("dictionary learning: non-finite signal values");
  // The signals that are not zero (a zero signal carries no pattern), a random subset of them.
  std::vector<int> usable;
  for (Eigen::Index i = 0; i < x_all.cols(); ++i) {
    if (x_all.col(i).squaredNorm() > 0) usable.push_back(static_cast<int>(i));
  }
  if (static_cast<int>(usable.size()) < o.atoms) {
    throw DataError("dictionary learning: " + std::to_string(usable.size()) +
                    " non-zero signals for " + std::to_string(o.atoms) + " atoms");
  }
  Rng rng(o.seed);
  Shuffle(usable, rng);
  if (static_cast<int>(usable.size()) > o.max_samples) usable.resize(o.max_samples);
  const int n = static_cast<int>(usable.size());
  Eigen::MatrixXf x(x_all.rows(), n);
  for (int i = 0; i < n; ++i) x.col(i) = x_all.col(usable[i]);

  // Atoms start as the first (shuffled) samples.
  Dictionary dict(x.leftCols(o.atoms));
  for (int it = 0; it < o.iterations; ++it) {
    const Eigen::MatrixXf s = EncodeAll(dict, x, o.nonzeros);
    // MOD: B = X S^T (S S^T + eps I)^-1.
    Eigen::MatrixXf sst = s * s.transpose();
    const float eps = 1e-6f * std::max(sst.trace() / static_cast<float>(o.atoms), 1e-12f);
    sst.diagonal().array() += eps;
    const Eigen::MatrixXf xst = x * s.transpose();
    Eigen::MatrixXf b = sst.ldlt().solve(xst.transpose()).transpose();
    // Unused atoms (or ones MOD shrank to nothing) become the worst-reconstructed samples.
    // So do atoms that duplicate an earlier one (|cos| > 0.99): two atoms on one pattern.
    std::vector<int> dead;
    for (int j = 0; j < o.atoms; ++j) {
      const float nj = b.col(j).norm();
      bool bad = s.row(j).cwiseAbs().maxCoeff() == 0 || !(nj > 1e-12f);
      for (int m = 0; m < j && !bad; ++m) {
        const float nm = b.col(m).norm();
        bad = nm > 1e-12f && std::abs(b.col(j).dot(b.col(m))) > 0.99f * nj * nm;
      }
      if (bad) dead.push_back(j);
    }
    if (!dead.empty()) {
      const Eigen::VectorXf err = (x - dict.basis() * s).colwise().squaredNorm().transpose();
      std::vector<int> order(n);
      std::iota(order.begin(), order.end(), 0);
      std::partial_sort(order.begin(), order.begin() + std::min<size_t>(dead.size(), n),
                        order.end(), [&](int a, int c) { return err[a] > err[c]; });
      for (size_t i = 0; i < dead.size(); ++i) b.col(dead[i]) = x.col(order[i % n]);
    }
    dict = Dictionary(std::move(b));
  }
  return dict;
}

double ReconstructionError(const Dictionary& b, const Eigen::MatrixXf& x, int nonzeros) {
  if (x.cols() == 0) return 0;
  const Eigen::MatrixXf s = EncodeAll(b, x, nonzeros);
  return (x - b.basis() * s).squaredNorm() / static_cast<double>(x.size());
}

Json Dictionary::ToJson() const {
  Json j = JsonHeader("dictionary", 1);
  j["dim"] = dim();
  j["atoms"] = atoms();
  j["basis"] = std::vector<float>(b_.data(), b_.data() + b_.size());
  return j;
}

Dictionary Dictionary::FromJson(const Json& j) {
  CheckJsonFormat(j, "dictionary", 1, "dictionary");
  const int d = j.at("dim").get<int>(), k = j.at("atoms").get<int>();
  const auto v = j.at("basis").get<std::vector<float>>();
  if (d < 1 || k < 1 || v.size() != static_cast<size_t>(d) * static_cast<size_t>(k)) {
    throw DataError("dictionary: basis does not hold dim x atoms values");
  }
  return Dictionary(Eigen::Map<const Eigen::MatrixXf>(v.data(), d, k), false);
}

}  // namespace hsm::learn
