#pragma once
// A C-SVC with an RBF kernel, trained by libsvm (Debian libsvm 3.24) and owning its support
// vectors, so it outlives the training data, copies freely and round-trips through JSON.
//
// Training is deterministic (libsvm's C-SVC solver uses no random numbers; its probability
// option -b 1 does, and is not used) and libsvm's progress printing is silenced.
//
// Class order: y holds class indices 0..K-1. Train passes libsvm the rows stably sorted by class,
// so libsvm's internal label order is ascending and the one-vs-one decision values come in
// libsvm's pair order over the sorted classes present, (c0,c1), (c0,c2), ..., (c1,c2), ...; a
// positive value votes for the first class of the pair. Classes absent from y are absent from
// the model. WriteLibsvmProblem writes the rows in that same order, so Debian's `svm-train -s 0
// -t 2 -c C -g GAMMA -e EPS -h SHRINKING` on the file builds the identical model (rho and
// sv_coef bit-identical) -- provided C and gamma are exactly representable as floats: Debian's
// svm-train 3.24 parses its numeric options with strtof, so `-g 0.1` trains with gamma
// 0.10000000149011612, not 0.1 (the models then differ in the last digits).
#include <libsvm/svm.h>

#include <span>
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/learn/matrix.h"

namespace hsm::learn {

struct SvmOptions {
  double c = 1;                               // box constraint C (> 0)
  double gamma = 0.1;                         // RBF kernel exp(-gamma |u - v|^2) (> 0)
  double eps = 1e-3;                          // libsvm's stopping tolerance (> 0)
  double cache_mb = 200;                      // kernel cache size in MB (> 0)
  bool shrinking = true;                      // libsvm's shrinking heuristics
  void Check() const;                         // ConfigError naming the bad option
  Json ToJson() const;                        // {"c", "gamma", "eps", "cache_mb", "shrinking"}
  static SvmOptions FromJson(const Json& j);  // DataError on a bad layout
};

class SvmModel {
 public:
  SvmModel() = default;
  SvmModel(const SvmModel& o);
  SvmModel(SvmModel&& o) noexcept;
  SvmModel& operator=(const SvmModel& o);
  SvmModel& operator=(SvmModel&& o) noexcept;
  ~SvmModel() = default;

  // x: one sample per row (finite values); y: class index >= 0 per row. DataError on empty data,
  // mismatched sizes, negative labels or non-finite values; ConfigError on bad options. With a
  // single class present no libsvm model is trained: Predict always returns that class and
  // there are no decision values.
  static SvmModel Train(const Matrix& x, std::span<const int> y, const SvmOptions& options);

  bool empty() const { return classes_.empty(); }
  int dim() const { return dim_; }
  const SvmOptions& options() const { return options_; }
  // Sorted class ids present in the training labels (libsvm's label order).
  const std::vector<int>& classes() const { return classes_; }
  int num_classes() const { return static_cast<int>(classes_.size()); }
  // K'(K'-1)/2 for the K' classes present.
  int num_pairs() const { return num_classes() * (num_classes() - 1) / 2; }
  int num_support_vectors() const { return static_cast<int>(sv_.rows); }
  const std::vector<int>& n_sv() const { return n_sv_; }   // per class of classes()
  const Matrix& support_vectors() const { return sv_; }    // grouped by class
  const std::vector<double>& rho() const { return rho_; }  // per pair
  // (K'-1) x num_support_vectors() coefficients, libsvm's sv_coef layout.
  const Matrix& sv_coef() const { return sv_coef_; }

  // The one-vs-one vote (libsvm's svm_predict; ties go to the smaller class id).
  int Predict(std::span<const double> x) const;
  // out (size num_pairs()) = libsvm's svm_predict_values decision values; returns the vote.
  int DecisionValues(std::span<const double> x, std::span<double> out) const;

  // {"format": "hsm.svm", "version": 1, "kernel": "rbf", "options", "dim", "classes", "n_sv",
  //  "rho", "sv_coef", "support_vectors"}; doubles round-trip exactly, the same model always
  // gives the same text.
  Json ToJson() const;
  static SvmModel FromJson(const Json& j);  // DataError on a bad layout

 private:
  void Rebuild();  // points view_ into this object's vectors

  SvmOptions options_;
  int dim_ = 0;
  std::vector<int> classes_;
  std::vector<int> n_sv_;
  std::vector<double> rho_;
  Matrix sv_coef_;
  Matrix sv_;
  // The libsvm view used for prediction: nodes of the support vectors (every feature, then the
  // -1 terminator) and the pointer arrays of an svm_model whose arrays all live in this object
  // (free_sv = 0, never passed to libsvm's free functions).
  std::vector<svm_node> sv_nodes_;
  std::vector<svm_node*> sv_ptrs_;
  std::vector<double*> coef_ptrs_;
  svm_model view_{};
};

// Writes the libsvm text format, one "label 1:v1 2:v2 ... d:vd" line per row (every feature,
// zeros included, 1-based indices, %.17g values, so the values round-trip exactly), the rows
// stably sorted by label as SvmModel::Train passes them to libsvm. IoError when it cannot write.
void WriteLibsvmProblem(const std::string& path, const Matrix& x, std::span<const int> y);

// libsvm's node form of a dense row: indices 1..d for every feature, then index -1. `out` must
// hold x.size() + 1 nodes.
void ToSvmNodes(std::span<const double> x, svm_node* out);

}  // namespace hsm::learn
