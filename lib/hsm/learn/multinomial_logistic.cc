#include "hsm/learn/multinomial_logistic.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"

namespace hsm::learn {
namespace {

// The optimisation problem over the free classes (present and not the reference): theta holds
// (intercept, w_1..w_D) per free class, q = D + 1 values each.
struct Problem {
  const Matrix* x = nullptr;
  std::span<const int> y;
  std::vector<double> s;  // sample weights
  double total = 0;       // sum of s
  std::vector<int> slot;  // class -> free index, or -1 (reference or absent)
  int m = 0;              // free classes
  int q = 0;              // D + 1
  double l2 = 0;
};

// f(theta) / S; with g / h also its gradient and Hessian. *nll = sum_i s_i (-log P(y_i | x_i)).
double Evaluate(const Problem& p, const Eigen::VectorXd& theta, Eigen::VectorXd* g,
                Eigen::MatrixXd* h, double* nll) {
  const int m = p.m, q = p.q, d = q - 1, n_par = m * q;
  if (g) g->setZero(n_par);
  if (h) h->setZero(n_par, n_par);
  std::vector<double> eta(m), prob(m), xt(q), xx(static_cast<size_t>(q) * q);
  double nll_sum = 0;
  for (int i = 0; i < p.x->rows; ++i) {
    const double s = p.s[i];
    if (s == 0) continue;
    const double* xi = p.x->row(i);
    xt[0] = 1;
    for (int u = 0; u < d; ++u) xt[u + 1] = xi[u];
    double mx = 0;  // the reference class' logit
    for (int j = 0; j < m; ++j) {
      const double* th = theta.data() + static_cast<ptrdiff_t>(j) * q;
      double e = th[0];
      for (int u = 0; u < d; ++u) e += th[u + 1] * xi[u];
      eta[j] = e;
      mx = std::max(mx, e);
    }
    double z = std::exp(-mx);
    for (int j = 0; j < m; ++j) z += std::exp(eta[j] - mx);
    const double lse = mx + std::log(z);
    for (int j = 0; j < m; ++j) prob[j] = std::exp(eta[j] - lse);
    const int yi = p.slot[p.y[i]];
    nll_sum += s * (lse - (yi >= 0 ? eta[yi] : 0.0));
    if (g) {
      for (int j = 0; j < m; ++j) {
        const double r = s * (prob[j] - (j == yi ? 1.0 : 0.0));
        double* gj = g->data() + static_cast<ptrdiff_t>(j) * q;
        for (int u = 0; u < q; ++u) gj[u] += r * xt[u];
      }
    }
    if (h) {
      for (int u = 0; u < q; ++u)
        for (int v = 0; v < q; ++v) xx[static_cast<size_t>(u) * q + v] = xt[u] * xt[v];
      double* hd = h->data();  // column-major n_par x n_par; upper blocks (j <= j2) only
      for (int j = 0; j < m; ++j) {
        for (int j2 = j; j2 < m; ++j2) {
          const double a = s * ((j == j2 ? prob[j] : 0.0) - prob[j] * prob[j2]);
          for (int v = 0; v < q; ++v) {
            double* col = hd + static_cast<ptrdiff_t>(j2 * q + v) * n_par + j * q;
            const double* xv = xx.data() + static_cast<size_t>(v) * q;  // symmetric
            for (int u = 0; u < q; ++u) col[u] += a * xv[u];
          }
        }
      }
    }
  }
  // Everything divided by S: the per-sample scale on which tol is defined.
  const double inv = 1.0 / p.total;
  const double l2 = p.l2 * inv;
  double penalty = 0;
  for (int j = 0; j < m; ++j)
    for (int u = 1; u < q; ++u) penalty += theta[j * q + u] * theta[j * q + u];
  if (g) {
    *g *= inv;
    for (int j = 0; j < m; ++j)
      for (int u = 1; u < q; ++u) (*g)[j * q + u] += l2 * theta[j * q + u];
  }
  if (h) {
    *h *= inv;
    for (int j = 0; j < m; ++j)
      for (int u = 1; u < q; ++u) (*h)(j * q + u, j * q + u) += l2;
    Eigen::MatrixXd full = h->selfadjointView<Eigen::Upper>();
    *h = std::move(full);
  }
  *nll = nll_sum;
  return (nll_sum + 0.5 * p.l2 * penalty) * inv;
}

std::vector<double> SampleWeights(std::span<const double> w, int n, const char* what) {
  if (w.empty()) return std::vector<double>(n, 1.0);
  HSM_CHECK(static_cast<int>(w.size()) == n, DataError, what, ": ", w.size(),
            " sample weights for ", n, " samples");
  for (double v : w)
    HSM_CHECK(std::isfinite(v) && v >= 0, DataError, what,
              ": sample weights must be finite and >= 0");
  return {w.begin(), w.end()};
}

void CheckData(const Matrix& x, std::span<const int> y, int k, const char* what) {
  HSM_CHECK(k >= 1, DataError, what, ": needs k >= 1 classes, got ", k);
  HSM_CHECK(static_cast<size_t>(x.rows) == y.size(), DataError, what, ": ", x.rows, " rows but ",
            y.size(), " labels");
  for (int i = 0; i < x.rows; ++i) {
    HSM_CHECK(y[i] >= 0 && y[i] < k, DataError, what, ": row ", i, " has label ", y[i],
              ", outside [0, ", k, ")");
    for (int u = 0; u < x.cols; ++u)
      HSM_CHECK(std::isfinite(x(i, u)), DataError, what, ": row ", i, " feature ", u,
                " is not finite");
  }
}

}  // namespace

void LogisticFitOptions::Check() const {
  HSM_CHECK(std::isfinite(l2) && l2 >= 0, ConfigError, "logistic fit: l2 must be >= 0, got ", l2);
  HSM_CHECK(max_iter >= 1, ConfigError, "logistic fit: max_iter must be >= 1, got ", max_iter);
  HSM_CHECK(std::isfinite(tol) && tol > 0, ConfigError, "logistic fit: tol must be > 0, got ", tol);
}

MultinomialLogistic::MultinomialLogistic(std::vector<double> intercepts, Matrix weights)
    : intercepts_(std::move(intercepts)), weights_(std::move(weights)) {
  HSM_CHECK(!intercepts_.empty() && weights_.rows == k(), DataError,
            "multinomial logistic: ", intercepts_.size(), " intercepts but ", weights_.rows,
            " weight rows (need k >= 1 of each)");
  for (double v : intercepts_)
    HSM_CHECK(std::isfinite(v), DataError, "multinomial logistic: an intercept is not finite");
  for (double v : weights_.data)
    HSM_CHECK(std::isfinite(v), DataError, "multinomial logistic: a weight is not finite");
}

MultinomialLogistic MultinomialLogistic::Fit(const Matrix& x, std::span<const int> y, int k,
                                             const LogisticFitOptions& options,
                                             std::span<const double> sample_weights) {
  const char* what = "multinomial logistic fit";
  options.Check();
  CheckData(x, y, k, what);
  Problem p;
  p.x = &x;
  p.y = y;
  p.s = SampleWeights(sample_weights, x.rows, what);
  p.q = x.cols + 1;
  p.l2 = options.l2;
  std::vector<double> class_total(k, 0.0);
  for (int i = 0; i < x.rows; ++i) class_total[y[i]] += p.s[i];
  for (double v : class_total) p.total += v;
  HSM_CHECK(p.total > 0, DataError, what, ": no samples (or all sample weights are zero)");
  int ref = -1;
  p.slot.assign(k, -1);
  std::vector<int> free_classes;
  for (int c = 0; c < k; ++c) {
    if (class_total[c] <= 0) continue;
    if (ref < 0) {
      ref = c;
    } else {
      p.slot[c] = p.m++;
      free_classes.push_back(c);
    }
  }
  const int q = p.q, n_par = p.m * q;
  // Start at the intercept-only maximum likelihood: logits log(S_c / S_ref), weights 0.
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(n_par);
  for (int j = 0; j < p.m; ++j)
    theta[j * q] = std::log(class_total[free_classes[j]] / class_total[ref]);

  Eigen::VectorXd g;
  Eigen::MatrixXd h;
  double nll = 0;
  double f = Evaluate(p, theta, &g, &h, &nll);
  int iter = 0;
  bool converged = false;
  double gmax = 0;
  for (;;) {
    gmax = n_par > 0 ? g.lpNorm<Eigen::Infinity>() : 0.0;
    if (gmax <= options.tol) {
      converged = true;
      break;
    }
    if (iter >= options.max_iter) break;
    // Newton direction when the Hessian factorises as positive definite, else steepest descent.
    Eigen::VectorXd dir;
    bool newton = false;
    Eigen::LDLT<Eigen::MatrixXd> ldlt(h);
    if (ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0).all()) {
      dir = -ldlt.solve(g);
      newton = dir.allFinite() && g.dot(dir) < 0;
    }
    auto line_search = [&](const Eigen::VectorXd& d, bool is_newton) {
      const double gd = g.dot(d);
      const double noise = 1e-12 * (1 + std::abs(f));  // f's rounding level
      double t = 1;
      for (int ls = 0; ls < 60; ++ls, t *= 0.5) {
        Eigen::VectorXd cand = theta + t * d;
        double nll_c = 0;
        const double fc = Evaluate(p, cand, nullptr, nullptr, &nll_c);
        if (!std::isfinite(fc)) continue;
        // Armijo; near the optimum the predicted decrease drops below f's rounding, where the
        // full Newton step (its quadratic model is then exact) is taken unless f clearly rises.
        const bool armijo = fc <= f + 1e-4 * t * gd;
        const bool tiny = is_newton && ls == 0 && -gd <= noise && fc <= f + noise;
        if (armijo || tiny) {
          theta = std::move(cand);
          return true;
        }
      }
      return false;
    };
    bool moved = newton && line_search(dir, true);
    if (!moved) moved = line_search(-g, false);
    if (!moved) break;  // no decrease along either direction: stalled at f's precision
    ++iter;
    f = Evaluate(p, theta, &g, &h, &nll);
  }

  const int d = x.cols;
  std::vector<double> intercepts(k, kAbsentIntercept);
  Matrix weights(k, d, 0.0);
  intercepts[ref] = 0;
  for (int j = 0; j < p.m; ++j) {
    const int c = free_classes[j];
    intercepts[c] = theta[j * q];
    for (int u = 0; u < d; ++u) weights(c, u) = theta[j * q + 1 + u];
  }
  MultinomialLogistic model(std::move(intercepts), std::move(weights));
  model.reference_ = ref;
  model.log_likelihood_ = -nll;
  model.objective_ = f * p.total;
  model.max_gradient_ = gmax;
  model.iterations_ = iter;
  model.converged_ = converged;
  return model;
}

void MultinomialLogistic::Predict(std::span<const double> x, std::span<double> probs) const {
  HSM_CHECK(static_cast<int>(x.size()) == dim(), DataError, "multinomial logistic: ", x.size(),
            " inputs, the model expects ", dim());
  HSM_CHECK(static_cast<int>(probs.size()) == k(), DataError,
            "multinomial logistic: ", probs.size(), " probability slots for ", k(), " classes");
  for (int c = 0; c < k(); ++c) {
    const double* w = weights_.row(c);
    double e = intercepts_[c];
    for (int u = 0; u < dim(); ++u) e += w[u] * x[u];
    probs[c] = e;
  }
  NormalizeLog(probs);
}

double MultinomialLogistic::Eq25Threshold(int c) const {
  HSM_CHECK(dim() == 1, DataError, "eq. 2.5 thresholds need a one-input model, this one has ",
            dim());
  const double w = weights_(c, 0);
  return w == 0 ? std::numeric_limits<double>::quiet_NaN() : -intercepts_[c] / w;
}

Json MultinomialLogistic::ToJson() const {
  Json w = Json::array();
  for (int c = 0; c < weights_.rows; ++c)
    w.push_back(std::vector<double>(weights_.row(c), weights_.row(c) + weights_.cols));
  return Json{{"format", "hsm.multinomial_logistic"},
              {"version", 1},
              {"k", k()},
              {"dim", dim()},
              {"reference", reference_},
              {"intercepts", intercepts_},
              {"weights", w},
              {"fit",
               {{"log_likelihood", log_likelihood_},
                {"objective", objective_},
                {"max_gradient", max_gradient_},
                {"iterations", iterations_},
                {"converged", converged_}}}};
}

MultinomialLogistic MultinomialLogistic::FromJson(const Json& j) {
  CheckJsonFormat(j, "multinomial_logistic", 1, "multinomial logistic model");
  try {
    const int k = j.at("k").get<int>();
    const int d = j.at("dim").get<int>();
    HSM_CHECK(k >= 1 && d >= 0, DataError, "multinomial logistic model: bad k or dim");
    const Json& jw = j.at("weights");
    HSM_CHECK(jw.is_array() && static_cast<int>(jw.size()) == k, DataError,
              "multinomial logistic model: \"weights\" needs ", k, " rows");
    Matrix w(k, d);
    for (int c = 0; c < k; ++c) {
      const auto r = jw[c].get<std::vector<double>>();
      HSM_CHECK(static_cast<int>(r.size()) == d, DataError, "multinomial logistic model: row ", c,
                " of \"weights\" needs ", d, " values");
      std::copy(r.begin(), r.end(), w.row(c));
    }
    MultinomialLogistic m(j.at("intercepts").get<std::vector<double>>(), std::move(w));
    HSM_CHECK(m.k() == k, DataError, "multinomial logistic model: \"intercepts\" needs ", k,
              " values");
    m.reference_ = j.at("reference").get<int>();
    HSM_CHECK(m.reference_ >= 0 && m.reference_ < k, DataError,
              "multinomial logistic model: bad reference class");
    const Json& fit = j.at("fit");
    m.log_likelihood_ = fit.at("log_likelihood").get<double>();
    m.objective_ = fit.at("objective").get<double>();
    m.max_gradient_ = fit.at("max_gradient").get<double>();
    m.iterations_ = fit.at("iterations").get<int>();
    m.converged_ = fit.at("converged").get<bool>();
    return m;
  } catch (const Json::exception& e) {
    throw DataError(std::string("multinomial logistic model: bad JSON: ") + e.what());
  }
}

Matrix LogisticObjectiveGradient(const MultinomialLogistic& model, const Matrix& x,
                                 std::span<const int> y, double l2,
                                 std::span<const double> sample_weights) {
  const char* what = "logistic gradient";
  CheckData(x, y, model.k(), what);
  HSM_CHECK(x.cols == model.dim(), DataError, what, ": ", x.cols, " features, the model has ",
            model.dim());
  const std::vector<double> s = SampleWeights(sample_weights, x.rows, what);
  const int k = model.k(), q = x.cols + 1;
  Matrix grad(k, q, 0.0);
  std::vector<double> prob(k);
  double total = 0;
  for (int i = 0; i < x.rows; ++i) {
    if (s[i] == 0) continue;
    total += s[i];
    model.Predict(x.Row(i), prob);
    for (int c = 0; c < k; ++c) {
      const double r = s[i] * (prob[c] - (c == y[i] ? 1.0 : 0.0));
      grad(c, 0) += r;
      for (int u = 1; u < q; ++u) grad(c, u) += r * x(i, u - 1);
    }
  }
  HSM_CHECK(total > 0, DataError, what, ": no samples with positive weight");
  for (int c = 0; c < k; ++c) {
    for (int u = 1; u < q; ++u) grad(c, u) += l2 * model.weights()(c, u - 1);
    for (int u = 0; u < q; ++u) grad(c, u) /= total;
  }
  return grad;
}

}  // namespace hsm::learn
