#pragma once
// L2-regularised multinomial logistic regression (softmax regression), fitted by maximum
// likelihood with Newton's method:
//   P(y = c | x) = exp(a_c + w_c . x) / sum_c' exp(a_c' + w_c' . x),   c = 0..K-1.
// It calibrates SVM decision values (CalibratedSvm) and fits the thesis' eq. 2.5 evidence model
// P(E = e | C) ∝ exp(w_e (C - b_e)): one scalar input x = C, weight w_e and intercept
// a_e = -w_e b_e, so b_e = -a_e / w_e (see Eq25Threshold).
//
// Fit minimises the weighted negative log-likelihood plus an L2 penalty on the weights (the
// intercepts are not penalised), i.e. the MAP fit under a N(0, 1/l2) prior per weight:
//   f = -sum_i s_i log P(y_i | x_i) + (l2 / 2) sum_c |w_c|^2,
// so the penalty's relative weight shrinks as data accumulate (scaling every sample weight by a
// acts like l2 / a). Convergence is tested on the gradient of f / S, S = sum_i s_i (the
// per-sample scale, so tol does not depend on the number of samples).
//
// Identifiability: the reference class (class 0, or the smallest class that has samples when
// class 0 has none) is fixed at zero intercept and weights. Newton steps solve the (K'-1)(D+1)
// Hessian (K' classes with samples) with Eigen's LDLT and a backtracking (Armijo) line search;
// when the Hessian is not positive definite the step falls back to the negative gradient.
// Separable data stays finite because of the penalty (it needs l2 > 0).
//
// Classes without samples (zero total weight): their maximum-likelihood intercept is -infinity,
// so they are left out of the optimisation and get zero weights and the fixed intercept
// kAbsentIntercept (-40) relative to the reference class: their probability is at most
// e^-40 ≈ 4e-18 for every x.
#include <span>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/learn/matrix.h"

namespace hsm::learn {

struct LogisticFitOptions {
  double l2 = 1e-3;    // penalty on the weights (not the intercepts), >= 0
  int max_iter = 100;  // Newton iterations, >= 1
  double tol = 1e-9;   // converged when every entry of grad(f) / S is at most tol in magnitude
  void Check() const;  // ConfigError naming the bad option
};

class MultinomialLogistic {
 public:
  static constexpr double kAbsentIntercept = -40.0;

  MultinomialLogistic() = default;
  // A model from its parameters: K intercepts and a K x D weight matrix (DataError on
  // mismatched sizes or non-finite values).
  MultinomialLogistic(std::vector<double> intercepts, Matrix weights);

  // x: N x D (D may be 0: intercepts only, i.e. the class frequencies); y: N labels in [0, k);
  // sample_weights: empty (all 1) or N finite values >= 0 with a positive sum. DataError on bad
  // data, ConfigError on bad options.
  static MultinomialLogistic Fit(const Matrix& x, std::span<const int> y, int k,
                                 const LogisticFitOptions& options = {},
                                 std::span<const double> sample_weights = {});

  int k() const { return static_cast<int>(intercepts_.size()); }
  int dim() const { return weights_.cols; }
  const std::vector<double>& intercepts() const { return intercepts_; }
  const Matrix& weights() const { return weights_; }  // K x D, row c = w_c
  int reference() const { return reference_; }

  // probs (size k()) = P(y = c | x). DataError on wrong sizes.
  void Predict(std::span<const double> x, std::span<double> probs) const;
  // The thesis' eq. 2.5 threshold b_c = -a_c / w_c of a one-input model (NaN when w_c = 0).
  double Eq25Threshold(int c) const;

  // Fit diagnostics (zero / false for a model built from parameters).
  double log_likelihood() const { return log_likelihood_; }  // sum_i s_i log P(y_i | x_i)
  double objective() const { return objective_; }            // f at the solution
  double max_gradient() const { return max_gradient_; }      // max |grad(f) / S| at the end
  int iterations() const { return iterations_; }             // Newton / gradient steps taken
  bool converged() const { return converged_; }

  // {"format": "hsm.multinomial_logistic", "version": 1, "k", "dim", "reference",
  //  "intercepts", "weights", "fit": {"log_likelihood", "objective", "max_gradient",
  //  "iterations", "converged"}}.
  Json ToJson() const;
  static MultinomialLogistic FromJson(const Json& j);  // DataError on a bad layout

 private:
  std::vector<double> intercepts_;
  Matrix weights_;
  int reference_ = 0;
  double log_likelihood_ = 0;
  double objective_ = 0;
  double max_gradient_ = 0;
  int iterations_ = 0;
  bool converged_ = false;
};

// The gradient of Fit's objective f divided by S (the total sample weight) at `model`'s
// parameters, K x (D+1): row c holds df/da_c, then df/dw_c (the reference and absent rows
// included, although Fit keeps them fixed). At a converged fit the other rows are ~0 (<= tol).
Matrix LogisticObjectiveGradient(const MultinomialLogistic& model, const Matrix& x,
                                 std::span<const int> y, double l2,
                                 std::span<const double> sample_weights = {});

}  // namespace hsm::learn
