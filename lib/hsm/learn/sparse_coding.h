#pragma once
// Sparse coding over a learned dictionary (thesis §2.3.1.2).
//
// A dictionary B = [b_1 ... b_k] (d x k, unit-norm columns) codes a signal x (d values) as a
// sparse s with x ~ B s. The thesis solves the elastic net of eq. 2.7 by coordinate descent;
// here the code is orthogonal matching pursuit (OMP, the l0-greedy coder: at most `nonzeros`
// atoms, each step the atom most correlated with the residual, then least squares on the chosen
// atoms), in the Gram form of Rubinstein, Zibulevsky and Elad ("Efficient implementation of the
// K-SVD algorithm using batch orthogonal matching pursuit", 2008): with G = B^T B precomputed, a
// step costs O(k T) after the one product B^T x, so thousands of patches per crop code in
// milliseconds. The l1 penalty's job (few non-zero weights) is done by the hard limit.
//
// Learning (eq. 2.8): the dictionary and the codes are optimised in turn, codes with the
// dictionary fixed (OMP), then the dictionary with the codes fixed (the method of optimal
// directions, MOD: the least-squares B = X S^T (S S^T + eps I)^-1, columns renormalised); an
// atom no code uses is replaced by the worst-reconstructed sample. Atoms start as random
// samples; the same seed gives the same dictionary.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "hsm/core/json.h"

namespace hsm::learn {

struct SparseCodingOptions {
  int atoms = 64;           // k, code words (thesis: 64)
  int nonzeros = 4;         // T, the most atoms in one code (1 <= T <= atoms)
  int iterations = 15;      // learning's alternations
  int max_samples = 50000;  // learning uses at most this many signals (a random subset)
  uint64_t seed = 1;
  void Check() const;  // ConfigError naming the option
  Json ToJson() const;
  static SparseCodingOptions FromJson(const Json& j);
};

// Scratch space of one coder (per thread), reused from code to code.
struct OmpWorkspace {
  Eigen::VectorXf alpha0, alpha, gamma, w;
  Eigen::MatrixXf l;  // Cholesky factor of G restricted to the chosen atoms
  std::vector<int> chosen;
};

class Dictionary {
 public:
  Dictionary() = default;
  // From atoms (d x k; each column is normalised; DataError on a zero or non-finite column).
  explicit Dictionary(Eigen::MatrixXf atoms);

  // Learns a dictionary from signals (one per column of x, d x n, finite); DataError when there
  // are fewer signals than atoms or non-finite values, ConfigError on bad options.
  static Dictionary Learn(const Eigen::MatrixXf& x, const SparseCodingOptions& o);

  bool empty() const { return b_.size() == 0; }
  int dim() const { return static_cast<int>(b_.rows()); }
  int atoms() const { return static_cast<int>(b_.cols()); }
  const Eigen::MatrixXf& basis() const { return b_; }

  // The OMP code of x (dim() values) with at most `nonzeros` atoms, into s (atoms() values,
  // zero except the chosen atoms). Stops early when the residual's correlation with every atom
  // falls below 1e-6 of x's largest correlation (an exact fit), or when the next atom is a
  // combination of those chosen (the code then has fewer atoms).
  void Encode(std::span<const float> x, int nonzeros, std::span<float> s, OmpWorkspace* ws) const;
  // The same from the product B^T x (atoms() values), for callers that code many signals at once
  // (one matrix product B^T X for all of them).
  void EncodeCorrelations(const float* btx, int nonzeros, float* s, OmpWorkspace* ws) const;

  // {"format": "hsm.dictionary", "version": 1, "dim", "atoms", "basis" (column after column)}
  Json ToJson() const;
  static Dictionary FromJson(const Json& j);  // DataError on a bad layout

 private:
  Dictionary(Eigen::MatrixXf atoms, bool normalise);
  Eigen::MatrixXf b_;     // d x k
  Eigen::MatrixXf gram_;  // k x k
};

// Mean squared residual ||x - B s||^2 / d over the columns of x, each coded with `nonzeros`.
double ReconstructionError(const Dictionary& b, const Eigen::MatrixXf& x, int nonzeros);

}  // namespace hsm::learn
