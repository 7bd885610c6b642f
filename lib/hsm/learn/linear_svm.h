#pragma once
// A linear SVM over subclasses, trained by liblinear (Debian liblinear 2.3), for the HOG context
// classifier of thesis §4.1.2.3: each training sample has a subclass (view segment x context, 48
// for 8 segments and 6 contexts) and the subclass's class (the context); liblinear trains one
// L2-regularised L2-loss SVM per subclass present (one-vs-rest, bias term), and a
// sample's class is the class of its highest-scoring subclass.
//
// Probabilities (for evidence records): the class scores s_c = max over c's subclasses of the
// decision value, turned into P(c) = softmax(s / temperature). Train fits the temperature on the
// training samples' own scores (minimum negative log-likelihood over a log-spaced search), a
// one-parameter calibration in the spirit of Platt's; training scores are over-confident, so
// callers with held-out scores (cross-validation) should Calibrate on those instead.
//
// The weights live in this object (liblinear's model is freed after training), so the model
// copies freely and round-trips through JSON. Training is deterministic: liblinear's dual
// coordinate descent shuffles with rand(), which Train seeds with a fixed value.
#include <span>
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/learn/matrix.h"

namespace hsm::learn {

struct LinearSvmOptions {
  double c = 1;      // box constraint C (> 0)
  double eps = 0.1;  // liblinear's stopping tolerance (> 0; its default for the dual solver)
  double bias = 1;   // the constant feature liblinear appends (>= 0; 0 = no bias term)
  // liblinear's solver for the L2-regularised L2-loss SVM: "dual" (coordinate descent, -s 1) or
  // "primal" (trust-region Newton, -s 2).
  std::string solver = "primal";
  void Check() const;  // ConfigError naming the bad option
  Json ToJson() const;
  static LinearSvmOptions FromJson(const Json& j);
};

class LinearSvm {
 public:
  LinearSvm() = default;
  // x: one sample per row (finite); subclass[i] >= 0; class_of[s] = the class of subclass s
  // (every subclass used must have one, >= 0); `classes` = the number of classes. DataError on
  // bad data, ConfigError on bad options. With one subclass present, that subclass always wins.
  static LinearSvm Train(const Matrix& x, std::span<const int> subclass,
                         std::span<const int> class_of, int classes,
                         const LinearSvmOptions& options);
  // The same on float rows (HOG features), without a double copy of the whole matrix. With
  // fit_temperature false the temperature stays 1 (for callers that Calibrate on held-out
  // scores, or only need scores).
  static LinearSvm Train(std::span<const std::vector<float>> x, std::span<const int> subclass,
                         std::span<const int> class_of, int classes,
                         const LinearSvmOptions& options, bool fit_temperature = true);

  bool empty() const { return subclasses_.empty(); }
  int dim() const { return dim_; }
  int classes() const { return classes_; }
  const std::vector<int>& subclasses() const { return subclasses_; }  // present, sorted
  double temperature() const { return temperature_; }

  // The winning subclass of x (size dim()).
  int PredictSubclass(std::span<const float> x) const;
  // The class of the winning subclass.
  int Predict(std::span<const float> x) const;
  // out (size classes()): P(class | x) as described above; classes without a subclass get 0.
  void Probabilities(std::span<const float> x, std::span<double> out) const;
  // The class scores s_c (-infinity for classes without a subclass).
  std::vector<double> ClassScores(std::span<const float> x) const;
  // Refits the temperature on class scores (of held-out samples) and their true classes.
  void Calibrate(const std::vector<std::vector<double>>& class_scores, std::span<const int> truth);

  // {"format": "hsm.linear-svm", "version": 1, "options", "dim", "classes", "subclasses",
  //  "class_of", "temperature", "weights" (per subclass: dim values, then the bias weight)}
  Json ToJson() const;
  static LinearSvm FromJson(const Json& j);  // DataError on a bad layout

 private:
  template <typename Row>
  static LinearSvm TrainRows(int n, int dim, const Row& row, std::span<const int> subclass,
                             std::span<const int> class_of, int classes,
                             const LinearSvmOptions& options, bool fit_temperature);
  void Scores(std::span<const float> x, std::vector<double>* subclass_scores) const;
  void ClassScores(const std::vector<double>& sub, std::vector<double>* cls) const;
  void FitTemperature(const std::vector<std::vector<double>>& class_scores,
                      std::span<const int> truth);

  LinearSvmOptions options_;
  int dim_ = 0, classes_ = 0;
  std::vector<int> subclasses_;         // present, sorted
  std::vector<int> class_of_;           // per entry of subclasses_
  std::vector<std::vector<double>> w_;  // per entry of subclasses_: dim_ + 1 values
  double temperature_ = 1;
};

}  // namespace hsm::learn
