#include "hsm/learn/calibrated_svm.h"

#include <algorithm>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/learn/cross_validation.h"
#include "hsm/learn/parallel.h"

namespace hsm::learn {
namespace {

// Index of pair (i, j), i < j, among n classes in libsvm's order (0,1), (0,2), ..., (1,2), ...
int PairIndex(int i, int j, int n) { return i * (2 * n - i - 1) / 2 + (j - i - 1); }

// Decision values of `fold_model` laid out as the pairs of `classes` (the full model's); pairs
// the fold model lacks get 0.
void MappedDecisionValues(const SvmModel& fold_model, const std::vector<int>& classes,
                          std::span<const double> x, std::span<double> out) {
  std::vector<double> own(fold_model.num_pairs());
  fold_model.DecisionValues(x, own);
  const std::vector<int>& fc = fold_model.classes();
  const int n = static_cast<int>(classes.size()), nf = static_cast<int>(fc.size());
  std::vector<int> pos(n, -1);  // position of classes[a] in the fold model, or -1
  for (int a = 0; a < n; ++a) {
    auto it = std::lower_bound(fc.begin(), fc.end(), classes[a]);
    if (it != fc.end() && *it == classes[a]) pos[a] = static_cast<int>(it - fc.begin());
  }
  int p = 0;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b, ++p)
      out[p] = pos[a] >= 0 && pos[b] >= 0 ? own[PairIndex(pos[a], pos[b], nf)] : 0.0;
}

}  // namespace

void CalibratedSvmOptions::Check() const {
  svm.Check();
  HSM_CHECK(calibration_folds >= 2, ConfigError,
            "calibrated svm: calibration_folds must be >= 2, got ", calibration_folds);
  HSM_CHECK(l2 >= 0 && l2 < 1e300, ConfigError, "calibrated svm: l2 must be >= 0, got ", l2);
  HSM_CHECK(threads >= 1, ConfigError, "calibrated svm: threads must be >= 1, got ", threads);
}

Json CalibratedSvmOptions::ToJson() const {
  return Json{{"svm", svm.ToJson()},
              {"calibration_folds", calibration_folds},
              {"calibrate", calibrate},
              {"seed", seed},
              {"l2", l2}};
}

CalibratedSvm CalibratedSvm::Train(const Matrix& x, std::span<const int> y, int k,
                                   const CalibratedSvmOptions& options,
                                   std::span<const std::string> groups) {
  options.Check();
  HSM_CHECK(k >= 1, DataError, "calibrated svm: needs k >= 1 classes, got ", k);
  HSM_CHECK(static_cast<size_t>(x.rows) == y.size(), DataError, "calibrated svm: ", x.rows,
            " rows but ", y.size(), " labels");
  HSM_CHECK(groups.empty() || groups.size() == y.size(), DataError,
            "calibrated svm: ", groups.size(), " groups for ", y.size(), " samples");
  for (size_t i = 0; i < y.size(); ++i)
    HSM_CHECK(y[i] >= 0 && y[i] < k, DataError, "calibrated svm: row ", i, " has label ", y[i],
              ", outside [0, ", k, ")");
  CalibratedSvm m;
  m.k_ = k;
  m.options_ = options;
  if (!options.calibrate) {
    m.svm_ = SvmModel::Train(x, y, options.svm);
    return m;
  }
  HSM_CHECK(x.rows >= 2, DataError, "calibrated svm: calibration needs at least 2 samples, got ",
            x.rows);
  const std::vector<Fold> folds = InnerFolds(y, groups, options.calibration_folds, options.seed);
  const int n_folds = static_cast<int>(folds.size());
  std::vector<SvmModel> models(n_folds + 1);  // [0] the full model, [f + 1] fold f's
  ParallelFor(n_folds + 1, options.threads, [&](int job) {
    if (job == 0) {
      models[0] = SvmModel::Train(x, y, options.svm);
    } else {
      const Fold& f = folds[job - 1];
      models[job] = SvmModel::Train(SelectRows(x, f.train), SelectItems(y, f.train), options.svm);
    }
  });
  m.svm_ = std::move(models[0]);
  const std::vector<int>& classes = m.svm_.classes();
  Matrix values(x.rows, m.svm_.num_pairs());
  for (int f = 0; f < n_folds; ++f)
    for (int i : folds[f].test)
      MappedDecisionValues(models[f + 1], classes, x.Row(i), values.Row(i));
  LogisticFitOptions fit;
  fit.l2 = options.l2;
  m.calibration_ = MultinomialLogistic::Fit(values, y, k, fit);
  return m;
}

void CalibratedSvm::Probabilities(std::span<const double> x, std::span<double> out) const {
  HSM_CHECK(!svm_.empty(), DataError, "calibrated svm: the model is not trained");
  HSM_CHECK(static_cast<int>(out.size()) == k_, DataError, "calibrated svm: ", out.size(),
            " probability slots for ", k_, " classes");
  std::vector<double> values(svm_.num_pairs());
  const int vote = svm_.DecisionValues(x, values);
  if (!calibration_) {
    std::fill(out.begin(), out.end(), 0.0);
    out[vote] = 1.0;
    return;
  }
  calibration_->Predict(values, out);
}

int CalibratedSvm::Predict(std::span<const double> x) const {
  if (!calibration_) return svm_.Predict(x);
  std::vector<double> p(k_);
  Probabilities(x, p);
  return Argmax(p);
}

Json CalibratedSvm::ToJson() const {
  return Json{{"format", "hsm.calibrated_svm"},
              {"version", 1},
              {"k", k_},
              {"options", options_.ToJson()},
              {"svm", svm_.ToJson()},
              {"calibration", calibration_ ? calibration_->ToJson() : Json(nullptr)}};
}

CalibratedSvm CalibratedSvm::FromJson(const Json& j) {
  CheckJsonFormat(j, "calibrated_svm", 1, "calibrated svm model");
  CalibratedSvm m;
  try {
    m.k_ = j.at("k").get<int>();
    const Json& o = j.at("options");
    m.options_.svm = SvmOptions::FromJson(o.at("svm"));
    m.options_.calibration_folds = o.at("calibration_folds").get<int>();
    m.options_.calibrate = o.at("calibrate").get<bool>();
    m.options_.seed = o.at("seed").get<uint64_t>();
    m.options_.l2 = o.at("l2").get<double>();
    m.svm_ = SvmModel::FromJson(j.at("svm"));
    if (!j.at("calibration").is_null())
      m.calibration_ = MultinomialLogistic::FromJson(j.at("calibration"));
  } catch (const Json::exception& e) {
    throw DataError(std::string("calibrated svm model: bad JSON: ") + e.what());
  }
  HSM_CHECK(m.k_ >= 1, DataError, "calibrated svm model: needs k >= 1");
  for (int c : m.svm_.classes())
    HSM_CHECK(c < m.k_, DataError, "calibrated svm model: svm class ", c, " outside [0, ", m.k_,
              ")");
  if (m.calibration_)
    HSM_CHECK(m.calibration_->k() == m.k_ && m.calibration_->dim() == m.svm_.num_pairs(), DataError,
              "calibrated svm model: the calibration model needs ", m.k_, " classes and ",
              m.svm_.num_pairs(), " inputs");
  return m;
}

}  // namespace hsm::learn
