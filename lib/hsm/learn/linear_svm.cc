#include "hsm/learn/linear_svm.h"

#include <linear.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

#include "hsm/core/error.h"

namespace hsm::learn {
namespace {

void QuietLiblinear(const char*) {}

// Mean negative log-likelihood of the truth under softmax(scores / t), over the samples whose
// true class has a score (held-out scores of a model that never saw a class have none).
double Nll(const std::vector<std::vector<double>>& s, std::span<const int> truth, double t) {
  double sum = 0;
  long n = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i][truth[i]])) continue;
    ++n;
    double mx = -std::numeric_limits<double>::infinity();
    for (double v : s[i])
      if (std::isfinite(v)) mx = std::max(mx, v);
    double z = 0;
    for (double v : s[i])
      if (std::isfinite(v)) z += std::exp((v - mx) / t);
    sum += -((s[i][truth[i]] - mx) / t - std::log(z));
  }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace

void LinearSvmOptions::Check() const {
  HSM_CHECK(std::isfinite(c) && c > 0, ConfigError, "linear_svm.c must be > 0, got ", c);
  HSM_CHECK(std::isfinite(eps) && eps > 0, ConfigError, "linear_svm.eps must be > 0, got ", eps);
  HSM_CHECK(std::isfinite(bias) && bias >= 0, ConfigError, "linear_svm.bias must be >= 0, got ",
            bias);
  HSM_CHECK(solver == "dual" || solver == "primal", ConfigError,
            "linear_svm.solver must be dual or primal, got '", solver, "'");
}

Json LinearSvmOptions::ToJson() const {
  return {{"c", c}, {"eps", eps}, {"bias", bias}, {"solver", solver}};
}

LinearSvmOptions LinearSvmOptions::FromJson(const Json& j) {
  LinearSvmOptions o;
  try {
    o.c = j.at("c").get<double>();
    o.eps = j.at("eps").get<double>();
    o.bias = j.at("bias").get<double>();
    o.solver = j.value("solver", std::string("dual"));
    o.Check();
  } catch (const Json::exception& e) {
    throw DataError(std::string("linear SVM options: ").append(e.what()));
  } catch (const ConfigError& e) {
    throw DataError(e.what());
  }
  return o;
}

template <typename Row>
LinearSvm LinearSvm::TrainRows(int n, int dim, const Row& row, std::span<const int> subclass,
                               std::span<const int> class_of, int classes,
                               const LinearSvmOptions& options, bool fit_temperature) {
  options.Check();
  HSM_CHECK(n > 0 && dim > 0, DataError, "LinearSvm: no training data (", n, " x ", dim, ")");
  HSM_CHECK(static_cast<int>(subclass.size()) == n, DataError, "LinearSvm: ", n, " rows but ",
            subclass.size(), " subclass labels");
  HSM_CHECK(classes >= 1, DataError, "LinearSvm: classes must be >= 1");
  LinearSvm m;
  m.options_ = options;
  m.dim_ = dim;
  m.classes_ = classes;
  std::map<int, int> count;
  for (int i = 0; i < n; ++i) {
    const int s = subclass[i];
    HSM_CHECK(s >= 0 && s < static_cast<int>(class_of.size()) && class_of[s] >= 0 &&
                  class_of[s] < classes,
              DataError, "LinearSvm: row ", i, " has subclass ", s, " without a class");
    ++count[s];
  }
  for (const auto& [s, c] : count) {
    m.subclasses_.push_back(s);
    m.class_of_.push_back(class_of[s]);
  }
  const int nsub = static_cast<int>(m.subclasses_.size());
  m.w_.assign(nsub, std::vector<double>(dim + 1, 0.0));
  if (nsub >= 2) {
    // liblinear's sparse rows: the non-zero values, then the bias node, then the terminator.
    std::vector<feature_node> nodes;
    std::vector<size_t> start(n);
    for (int i = 0; i < n; ++i) {
      start[i] = nodes.size();
      const auto r = row(i);
      HSM_CHECK(static_cast<int>(r.size()) == dim, DataError, "LinearSvm: row ", i, " has ",
                r.size(), " values, expected ", dim);
      for (int j = 0; j < dim; ++j) {
        const double v = r[j];
        HSM_CHECK(std::isfinite(v), DataError, "LinearSvm: row ", i, " value ", j,
                  " is not finite");
        if (v != 0) nodes.push_back({j + 1, v});
      }
      if (options.bias > 0) nodes.push_back({dim + 1, options.bias});
      nodes.push_back({-1, 0});
    }
    std::vector<feature_node*> x(n);
    for (int i = 0; i < n; ++i) x[i] = nodes.data() + start[i];
    std::vector<double> y(subclass.begin(), subclass.end());
    problem prob{};
    prob.l = n;
    prob.n = options.bias > 0 ? dim + 1 : dim;
    prob.y = y.data();
    prob.x = x.data();
    prob.bias = options.bias > 0 ? options.bias : -1;
    parameter param{};
    param.solver_type = options.solver == "dual" ? L2R_L2LOSS_SVC_DUAL : L2R_L2LOSS_SVC;
    param.eps = options.eps;
    param.C = options.c;
    if (const char* err = check_parameter(&prob, &param))
      throw ConfigError(std::string("liblinear: ").append(err));
    set_print_string_function(&QuietLiblinear);
    std::srand(1);  // liblinear's coordinate descent shuffles with rand()
    model* lm = train(&prob, &param);
    HSM_CHECK(lm != nullptr, DataError, "liblinear: training failed");
    std::vector<int> labels(get_nr_class(lm));
    get_labels(lm, labels.data());
    for (int li = 0; li < static_cast<int>(labels.size()); ++li) {
      const int k = static_cast<int>(
          std::lower_bound(m.subclasses_.begin(), m.subclasses_.end(), labels[li]) -
          m.subclasses_.begin());
      for (int j = 0; j < dim; ++j) m.w_[k][j] = get_decfun_coef(lm, j + 1, li);
      m.w_[k][dim] = get_decfun_bias(lm, li);
    }
    free_and_destroy_model(&lm);
  }
  if (!fit_temperature) return m;
  // The temperature, on the training rows' class scores.
  std::vector<std::vector<double>> scores(n);
  std::vector<int> truth(n);
  std::vector<double> sub;
  std::vector<float> xf(dim);
  for (int i = 0; i < n; ++i) {
    const auto r = row(i);
    for (int j = 0; j < dim; ++j) xf[j] = static_cast<float>(r[j]);
    m.Scores(xf, &sub);
    m.ClassScores(sub, &scores[i]);
    truth[i] = class_of[subclass[i]];
  }
  m.FitTemperature(scores, truth);
  return m;
}

LinearSvm LinearSvm::Train(const Matrix& x, std::span<const int> subclass,
                           std::span<const int> class_of, int classes,
                           const LinearSvmOptions& options) {
  return TrainRows(
      x.rows, x.cols, [&](int i) { return x.Row(i); }, subclass, class_of, classes, options, true);
}

LinearSvm LinearSvm::Train(std::span<const std::vector<float>> x, std::span<const int> subclass,
                           std::span<const int> class_of, int classes,
                           const LinearSvmOptions& options, bool fit_temperature) {
  const int dim = x.empty() ? 0 : static_cast<int>(x[0].size());
  return TrainRows(
      static_cast<int>(x.size()), dim, [&](int i) { return std::span<const float>(x[i]); },
      subclass, class_of, classes, options, fit_temperature);
}

void LinearSvm::Scores(std::span<const float> x, std::vector<double>* out) const {
  HSM_CHECK(static_cast<int>(x.size()) == dim_, DataError, "LinearSvm: ", x.size(),
            " features, the model has ", dim_);
  out->assign(subclasses_.size(), 0.0);
  for (size_t k = 0; k < subclasses_.size(); ++k) {
    const std::vector<double>& w = w_[k];
    double s = w[dim_];
    for (int j = 0; j < dim_; ++j) s += w[j] * x[j];
    (*out)[k] = s;
  }
}

void LinearSvm::ClassScores(const std::vector<double>& sub, std::vector<double>* cls) const {
  cls->assign(classes_, -std::numeric_limits<double>::infinity());
  for (size_t k = 0; k < sub.size(); ++k)
    (*cls)[class_of_[k]] = std::max((*cls)[class_of_[k]], sub[k]);
}

void LinearSvm::FitTemperature(const std::vector<std::vector<double>>& s,
                               std::span<const int> truth) {
  temperature_ = 1;
  if (subclasses_.size() < 2) return;
  // Log-spaced scan over 1e-3 .. 1e3, then golden-section refinement in log t.
  double best = std::numeric_limits<double>::infinity(), best_lt = 0;
  for (double lt = -3; lt <= 3 + 1e-9; lt += 0.25) {
    const double v = Nll(s, truth, std::pow(10.0, lt));
    if (v < best) best = v, best_lt = lt;
  }
  double a = best_lt - 0.25, b = best_lt + 0.25;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 30; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (Nll(s, truth, std::pow(10.0, c)) < Nll(s, truth, std::pow(10.0, d)))
      b = d;
    else
      a = c;
  }
  temperature_ = std::pow(10.0, (a + b) / 2);
}

std::vector<double> LinearSvm::ClassScores(std::span<const float> x) const {
  std::vector<double> sub, cls;
  Scores(x, &sub);
  ClassScores(sub, &cls);
  return cls;
}

void LinearSvm::Calibrate(const std::vector<std::vector<double>>& class_scores,
                          std::span<const int> truth) {
  HSM_CHECK(class_scores.size() == truth.size() && !truth.empty(), DataError,
            "LinearSvm::Calibrate: ", class_scores.size(), " scores for ", truth.size(), " labels");
  for (size_t i = 0; i < truth.size(); ++i)
    HSM_CHECK(static_cast<int>(class_scores[i].size()) == classes_ && truth[i] >= 0 &&
                  truth[i] < classes_,
              DataError, "LinearSvm::Calibrate: sample ", i, " is malformed");
  FitTemperature(class_scores, truth);
}

int LinearSvm::PredictSubclass(std::span<const float> x) const {
  HSM_CHECK(!empty(), DataError, "LinearSvm: empty model");
  std::vector<double> s;
  Scores(x, &s);
  return subclasses_[std::max_element(s.begin(), s.end()) - s.begin()];
}

int LinearSvm::Predict(std::span<const float> x) const {
  HSM_CHECK(!empty(), DataError, "LinearSvm: empty model");
  std::vector<double> s;
  Scores(x, &s);
  return class_of_[std::max_element(s.begin(), s.end()) - s.begin()];
}

void LinearSvm::Probabilities(std::span<const float> x, std::span<double> out) const {
  HSM_CHECK(!empty(), DataError, "LinearSvm: empty model");
  HSM_CHECK(static_cast<int>(out.size()) == classes_, DataError, "LinearSvm: ", out.size(),
            " outputs for ", classes_, " classes");
  std::vector<double> sub, cls;
  Scores(x, &sub);
  ClassScores(sub, &cls);
  const double mx = *std::max_element(cls.begin(), cls.end());
  double z = 0;
  for (int c = 0; c < classes_; ++c) {
    out[c] = std::isfinite(cls[c]) ? std::exp((cls[c] - mx) / temperature_) : 0.0;
    z += out[c];
  }
  for (double& v : out) v /= z;
}

Json LinearSvm::ToJson() const {
  Json w = Json::array();
  for (const auto& v : w_) w.push_back(v);
  return {{"format", "hsm.linear-svm"},
          {"version", 1},
          {"options", options_.ToJson()},
          {"dim", dim_},
          {"classes", classes_},
          {"subclasses", subclasses_},
          {"class_of", class_of_},
          {"temperature", temperature_},
          {"weights", w}};
}

LinearSvm LinearSvm::FromJson(const Json& j) {
  LinearSvm m;
  try {
    HSM_CHECK(j.at("format") == "hsm.linear-svm" && j.at("version") == 1, DataError,
              "not an hsm.linear-svm version 1 model");
    m.options_ = LinearSvmOptions::FromJson(j.at("options"));
    m.dim_ = j.at("dim").get<int>();
    m.classes_ = j.at("classes").get<int>();
    m.subclasses_ = j.at("subclasses").get<std::vector<int>>();
    m.class_of_ = j.at("class_of").get<std::vector<int>>();
    m.temperature_ = j.at("temperature").get<double>();
    m.w_ = j.at("weights").get<std::vector<std::vector<double>>>();
  } catch (const Json::exception& e) {
    throw DataError(std::string("linear SVM model: ").append(e.what()));
  }
  HSM_CHECK(m.dim_ > 0 && m.classes_ > 0 && !m.subclasses_.empty() &&
                m.class_of_.size() == m.subclasses_.size() && m.w_.size() == m.subclasses_.size() &&
                std::is_sorted(m.subclasses_.begin(), m.subclasses_.end()) &&
                std::isfinite(m.temperature_) && m.temperature_ > 0,
            DataError, "linear SVM model: inconsistent sizes");
  for (size_t k = 0; k < m.w_.size(); ++k)
    HSM_CHECK(static_cast<int>(m.w_[k].size()) == m.dim_ + 1 && m.class_of_[k] >= 0 &&
                  m.class_of_[k] < m.classes_,
              DataError, "linear SVM model: subclass ", k, " is malformed");
  return m;
}

}  // namespace hsm::learn
