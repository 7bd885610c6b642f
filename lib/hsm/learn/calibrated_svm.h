#pragma once
// A probabilistic SVM with deterministic calibration (in place of libsvm's -b 1, which draws
// from rand()):
//  1. the RBF C-SVC is trained on all the data;
//  2. the data are split into calibration_folds folds -- StratifiedKFold(y, folds, seed), or,
//     when `groups` (e.g. person ids) has at least 2 distinct values, GroupKFold(groups, folds,
//     seed), so the calibration data are person-held-out -- and an SVM trained on each fold's
//     complement gives the fold's held-out decision values;
//  3. a MultinomialLogistic (l2 = options.l2) maps those cross-validated decision values to
//     the probabilities of all K classes of the label set.
// Decision values follow the full model's pair layout (SvmModel::DecisionValues); a pair that a
// fold model cannot evaluate, because one of its classes had no training samples in that fold,
// gets the neutral value 0. Classes absent from the training labels get probability <= e^-40
// (MultinomialLogistic::kAbsentIntercept). With calibrate = false the probabilities are the
// one-hot vector of the SVM's vote. The full and fold models train in parallel on `threads`
// std::threads; the model (and its JSON) does not depend on the thread count.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "hsm/core/json.h"
#include "hsm/learn/matrix.h"
#include "hsm/learn/multinomial_logistic.h"
#include "hsm/learn/svm.h"

namespace hsm::learn {

struct CalibratedSvmOptions {
  SvmOptions svm;
  int calibration_folds = 5;  // >= 2 (clamped to the number of samples / groups)
  bool calibrate = true;
  uint64_t seed = 1;  // of the calibration folds
  double l2 = 1e-2;   // the calibration model's penalty
  int threads = 1;
  void Check() const;   // ConfigError naming the bad option
  Json ToJson() const;  // every option but threads (results do not depend on it)
};

class CalibratedSvm {
 public:
  CalibratedSvm() = default;

  // x: N x D; y: N labels in [0, k); groups: empty or N group names. DataError on bad data
  // (calibration also needs at least 2 samples), ConfigError on bad options.
  static CalibratedSvm Train(const Matrix& x, std::span<const int> y, int k,
                             const CalibratedSvmOptions& options,
                             std::span<const std::string> groups = {});

  int k() const { return k_; }
  int dim() const { return svm_.dim(); }
  const SvmModel& svm() const { return svm_; }
  bool calibrated() const { return calibration_.has_value(); }
  const MultinomialLogistic* calibration() const { return calibration_ ? &*calibration_ : nullptr; }
  const CalibratedSvmOptions& options() const { return options_; }

  // argmax of Probabilities (ties: the smaller class), or the SVM's vote when uncalibrated.
  int Predict(std::span<const double> x) const;
  // out (size k()) = P(class | x), summing to 1.
  void Probabilities(std::span<const double> x, std::span<double> out) const;

  // {"format": "hsm.calibrated_svm", "version": 1, "k", "options", "svm": SvmModel JSON,
  //  "calibration": MultinomialLogistic JSON or null}.
  Json ToJson() const;
  static CalibratedSvm FromJson(const Json& j);  // DataError on a bad layout

 private:
  int k_ = 0;
  CalibratedSvmOptions options_;
  SvmModel svm_;
  std::optional<MultinomialLogistic> calibration_;
};

}  // namespace hsm::learn
