#include "hsm/learn/svm.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>

#include "hsm/core/error.h"
#include "hsm/core/file.h"

namespace hsm::learn {
namespace {

void QuietLibsvm(const char*) {}

// libsvm prints training progress through a global function pointer; point it at a no-op
// once, before the first training (a function-local static initialises thread-safely).
void SilenceLibsvm() {
  static const bool done = [] {
    svm_set_print_string_function(&QuietLibsvm);
    return true;
  }();
  (void)done;
}

// Row indices stably sorted by label.
std::vector<int> OrderByLabel(std::span<const int> y) {
  std::vector<int> order(y.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return y[a] < y[b]; });
  return order;
}

void CheckProblem(const Matrix& x, std::span<const int> y, const char* what) {
  HSM_CHECK(x.rows > 0, DataError, what, ": no training samples");
  HSM_CHECK(static_cast<size_t>(x.rows) == y.size(), DataError, what, ": ", x.rows, " rows but ",
            y.size(), " labels");
  HSM_CHECK(x.cols > 0, DataError, what, ": samples have no features");
  for (int i = 0; i < x.rows; ++i) {
    HSM_CHECK(y[i] >= 0, DataError, what, ": row ", i, " has the negative label ", y[i]);
    for (int j = 0; j < x.cols; ++j)
      HSM_CHECK(std::isfinite(x(i, j)), DataError, what, ": row ", i, " feature ", j,
                " is not finite");
  }
}

svm_parameter LibsvmParameter(const SvmOptions& o) {
  svm_parameter p{};
  p.svm_type = C_SVC;
  p.kernel_type = RBF;
  p.degree = 3;
  p.gamma = o.gamma;
  p.coef0 = 0;
  p.cache_size = o.cache_mb;
  p.eps = o.eps;
  p.C = o.c;
  p.nr_weight = 0;
  p.weight_label = nullptr;
  p.weight = nullptr;
  p.nu = 0.5;
  p.p = 0.1;
  p.shrinking = o.shrinking ? 1 : 0;
  p.probability = 0;
  return p;
}

struct ModelDeleter {
  void operator()(svm_model* m) const { svm_free_and_destroy_model(&m); }
};

Matrix MatrixFromJson(const Json& j, int rows, int cols, const char* key) {
  HSM_CHECK(j.is_array() && static_cast<int>(j.size()) == rows, DataError, "svm model: \"", key,
            "\" needs ", rows, " rows");
  Matrix m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    const auto r = j[i].get<std::vector<double>>();
    HSM_CHECK(static_cast<int>(r.size()) == cols, DataError, "svm model: \"", key, "\" row ", i,
              " has ", r.size(), " values, expected ", cols);
    for (int k = 0; k < cols; ++k) {
      HSM_CHECK(std::isfinite(r[k]), DataError, "svm model: \"", key, "\" has a non-finite value");
      m(i, k) = r[k];
    }
  }
  return m;
}

Json MatrixToJson(const Matrix& m) {
  Json a = Json::array();
  for (int i = 0; i < m.rows; ++i) a.push_back(std::vector<double>(m.row(i), m.row(i) + m.cols));
  return a;
}

}  // namespace

void SvmOptions::Check() const {
  HSM_CHECK(std::isfinite(c) && c > 0, ConfigError, "svm: C must be > 0, got ", c);
  HSM_CHECK(std::isfinite(gamma) && gamma > 0, ConfigError, "svm: gamma must be > 0, got ", gamma);
  HSM_CHECK(std::isfinite(eps) && eps > 0, ConfigError, "svm: eps must be > 0, got ", eps);
  HSM_CHECK(std::isfinite(cache_mb) && cache_mb > 0, ConfigError, "svm: cache_mb must be > 0, got ",
            cache_mb);
}

Json SvmOptions::ToJson() const {
  return Json{
      {"c", c}, {"gamma", gamma}, {"eps", eps}, {"cache_mb", cache_mb}, {"shrinking", shrinking}};
}

SvmOptions SvmOptions::FromJson(const Json& j) {
  SvmOptions o;
  try {
    o.c = j.at("c").get<double>();
    o.gamma = j.at("gamma").get<double>();
    o.eps = j.at("eps").get<double>();
    o.cache_mb = j.at("cache_mb").get<double>();
    o.shrinking = j.at("shrinking").get<bool>();
  } catch (const Json::exception& e) {
    throw DataError(std::string("svm options: bad JSON: ") + e.what());
  }
  try {
    o.Check();
  } catch (const ConfigError& e) {
    throw DataError(e.what());
  }
  return o;
}

void ToSvmNodes(std::span<const double> x, svm_node* out) {
  const int d = static_cast<int>(x.size());
  for (int j = 0; j < d; ++j) out[j] = svm_node{j + 1, x[j]};
  out[d] = svm_node{-1, 0.0};
}

SvmModel::SvmModel(const SvmModel& o)
    : options_(o.options_),
      dim_(o.dim_),
      classes_(o.classes_),
      n_sv_(o.n_sv_),
      rho_(o.rho_),
      sv_coef_(o.sv_coef_),
      sv_(o.sv_) {
  Rebuild();
}

SvmModel::SvmModel(SvmModel&& o) noexcept
    : options_(o.options_),
      dim_(o.dim_),
      classes_(std::move(o.classes_)),
      n_sv_(std::move(o.n_sv_)),
      rho_(std::move(o.rho_)),
      sv_coef_(std::move(o.sv_coef_)),
      sv_(std::move(o.sv_)),
      sv_nodes_(std::move(o.sv_nodes_)),
      sv_ptrs_(std::move(o.sv_ptrs_)),
      coef_ptrs_(std::move(o.coef_ptrs_)),
      view_(o.view_) {  // moved vectors keep their buffers, so the view's pointers stay valid
  o = SvmModel();
}

SvmModel& SvmModel::operator=(const SvmModel& o) {
  if (this != &o) *this = SvmModel(o);
  return *this;
}

SvmModel& SvmModel::operator=(SvmModel&& o) noexcept {
  if (this == &o) return *this;
  options_ = o.options_;
  dim_ = o.dim_;
  classes_ = std::move(o.classes_);
  n_sv_ = std::move(o.n_sv_);
  rho_ = std::move(o.rho_);
  sv_coef_ = std::move(o.sv_coef_);
  sv_ = std::move(o.sv_);
  sv_nodes_ = std::move(o.sv_nodes_);
  sv_ptrs_ = std::move(o.sv_ptrs_);
  coef_ptrs_ = std::move(o.coef_ptrs_);
  view_ = o.view_;
  o.dim_ = 0;
  o.classes_.clear();
  o.n_sv_.clear();
  o.rho_.clear();
  o.sv_coef_ = Matrix();
  o.sv_ = Matrix();
  o.sv_nodes_.clear();
  o.sv_ptrs_.clear();
  o.coef_ptrs_.clear();
  o.view_ = svm_model{};
  return *this;
}

void SvmModel::Rebuild() {
  const int l = sv_.rows;
  const size_t stride = static_cast<size_t>(dim_) + 1;
  sv_nodes_.assign(static_cast<size_t>(l) * stride, svm_node{-1, 0.0});
  sv_ptrs_.assign(l, nullptr);
  for (int i = 0; i < l; ++i) {
    sv_ptrs_[i] = sv_nodes_.data() + static_cast<size_t>(i) * stride;
    ToSvmNodes(sv_.Row(i), sv_ptrs_[i]);
  }
  coef_ptrs_.assign(sv_coef_.rows, nullptr);
  for (int k = 0; k < sv_coef_.rows; ++k) coef_ptrs_[k] = sv_coef_.row(k);
  view_ = svm_model{};
  view_.param = LibsvmParameter(options_);
  view_.nr_class = num_classes();
  view_.l = l;
  view_.SV = sv_ptrs_.data();
  view_.sv_coef = coef_ptrs_.data();
  view_.rho = rho_.data();
  view_.probA = nullptr;
  view_.probB = nullptr;
  view_.sv_indices = nullptr;
  view_.label = classes_.data();
  view_.nSV = n_sv_.data();
  view_.free_sv = 0;
}

SvmModel SvmModel::Train(const Matrix& x, std::span<const int> y, const SvmOptions& options) {
  options.Check();
  CheckProblem(x, y, "svm training");
  const std::vector<int> order = OrderByLabel(y);
  SvmModel m;
  m.options_ = options;
  m.dim_ = x.cols;
  for (int i : order)
    if (m.classes_.empty() || m.classes_.back() != y[i]) m.classes_.push_back(y[i]);
  const int k = m.num_classes();
  if (k == 1) {  // nothing to separate: the constant classifier
    m.n_sv_ = {0};
    m.sv_ = Matrix(0, x.cols);
    m.Rebuild();
    return m;
  }

  const int n = x.rows;
  const size_t stride = static_cast<size_t>(x.cols) + 1;
  std::vector<svm_node> nodes(static_cast<size_t>(n) * stride);
  std::vector<svm_node*> rows(n);
  std::vector<double> labels(n);
  for (int r = 0; r < n; ++r) {
    rows[r] = nodes.data() + static_cast<size_t>(r) * stride;
    ToSvmNodes(x.Row(order[r]), rows[r]);
    labels[r] = static_cast<double>(y[order[r]]);
  }
  svm_problem prob{n, labels.data(), rows.data()};
  svm_parameter param = LibsvmParameter(options);
  if (const char* err = svm_check_parameter(&prob, &param))
    throw ConfigError(std::string("svm: ") + err);
  SilenceLibsvm();
  std::unique_ptr<svm_model, ModelDeleter> raw(svm_train(&prob, &param));
  HSM_CHECK(raw && raw->nr_class == k, DataError, "svm training: libsvm returned ",
            raw ? raw->nr_class : 0, " classes, expected ", k);
  for (int c = 0; c < k; ++c)
    HSM_CHECK(raw->label[c] == m.classes_[c], DataError,
              "svm training: libsvm's label order differs from the sorted classes");
  const int l = raw->l;
  m.n_sv_.assign(raw->nSV, raw->nSV + k);
  m.rho_.assign(raw->rho, raw->rho + k * (k - 1) / 2);
  m.sv_coef_ = Matrix(k - 1, l);
  for (int c = 0; c < k - 1; ++c)
    std::copy(raw->sv_coef[c], raw->sv_coef[c] + l, m.sv_coef_.row(c));
  m.sv_ = Matrix(l, x.cols);
  for (int i = 0; i < l; ++i)
    for (const svm_node* p = raw->SV[i]; p->index != -1; ++p) m.sv_(i, p->index - 1) = p->value;
  m.Rebuild();
  return m;
}

int SvmModel::DecisionValues(std::span<const double> x, std::span<double> out) const {
  HSM_CHECK(!empty(), DataError, "svm: the model is not trained");
  HSM_CHECK(static_cast<int>(x.size()) == dim_, DataError, "svm: a sample has ", x.size(),
            " features, the model expects ", dim_);
  HSM_CHECK(static_cast<int>(out.size()) == num_pairs(), DataError, "svm: ", out.size(),
            " decision value slots for ", num_pairs(), " class pairs");
  for (double v : x) HSM_CHECK(std::isfinite(v), DataError, "svm: a sample has a non-finite value");
  if (num_classes() == 1) return classes_[0];
  constexpr int kStack = 64;
  svm_node stack[kStack];
  std::vector<svm_node> heap;
  svm_node* nodes = stack;
  if (dim_ + 1 > kStack) {
    heap.resize(dim_ + 1);
    nodes = heap.data();
  }
  ToSvmNodes(x, nodes);
  return static_cast<int>(svm_predict_values(&view_, nodes, out.data()));
}

int SvmModel::Predict(std::span<const double> x) const {
  constexpr int kStack = 64;
  double stack[kStack];
  std::vector<double> heap;
  double* values = stack;
  if (num_pairs() > kStack) {
    heap.resize(num_pairs());
    values = heap.data();
  }
  return DecisionValues(x, {values, static_cast<size_t>(num_pairs())});
}

Json SvmModel::ToJson() const {
  return Json{{"format", "hsm.svm"},
              {"version", 1},
              {"kernel", "rbf"},
              {"options", options_.ToJson()},
              {"dim", dim_},
              {"classes", classes_},
              {"n_sv", n_sv_},
              {"rho", rho_},
              {"sv_coef", MatrixToJson(sv_coef_)},
              {"support_vectors", MatrixToJson(sv_)}};
}

SvmModel SvmModel::FromJson(const Json& j) {
  CheckJsonFormat(j, "svm", 1, "svm model");
  SvmModel m;
  try {
    HSM_CHECK(j.at("kernel").get<std::string>() == "rbf", DataError,
              "svm model: only the \"rbf\" kernel is supported");
    m.options_ = SvmOptions::FromJson(j.at("options"));
    m.dim_ = j.at("dim").get<int>();
    m.classes_ = j.at("classes").get<std::vector<int>>();
    m.n_sv_ = j.at("n_sv").get<std::vector<int>>();
    m.rho_ = j.at("rho").get<std::vector<double>>();
    const int k = m.num_classes();
    HSM_CHECK(m.dim_ > 0 && k > 0, DataError, "svm model: needs dim > 0 and at least one class");
    for (int c = 0; c < k; ++c)
      HSM_CHECK(m.classes_[c] >= 0 && (c == 0 || m.classes_[c] > m.classes_[c - 1]), DataError,
                "svm model: classes must be distinct, >= 0 and ascending");
    HSM_CHECK(static_cast<int>(m.n_sv_.size()) == k, DataError, "svm model: n_sv needs ", k,
              " values");
    int l = 0;
    for (int v : m.n_sv_) {
      HSM_CHECK(v >= 0, DataError, "svm model: negative n_sv");
      l += v;
    }
    HSM_CHECK(static_cast<int>(m.rho_.size()) == m.num_pairs(), DataError, "svm model: rho needs ",
              m.num_pairs(), " values");
    for (double v : m.rho_) HSM_CHECK(std::isfinite(v), DataError, "svm model: rho not finite");
    m.sv_coef_ = MatrixFromJson(j.at("sv_coef"), k - 1, l, "sv_coef");
    m.sv_ = MatrixFromJson(j.at("support_vectors"), l, m.dim_, "support_vectors");
  } catch (const Json::exception& e) {
    throw DataError(std::string("svm model: bad JSON: ") + e.what());
  }
  m.Rebuild();
  return m;
}

void WriteLibsvmProblem(const std::string& path, const Matrix& x, std::span<const int> y) {
  CheckProblem(x, y, "libsvm problem");
  std::string text;
  char buf[64];
  for (int i : OrderByLabel(y)) {
    text += std::to_string(y[i]);
    for (int j = 0; j < x.cols; ++j) {
      std::snprintf(buf, sizeof buf, " %d:%.17g", j + 1, x(i, j));
      text += buf;
    }
    text += '\n';
  }
  AtomicWriteFile(path, text);
}

}  // namespace hsm::learn
