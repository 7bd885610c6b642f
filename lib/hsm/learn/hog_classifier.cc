#include "hsm/learn/hog_classifier.h"

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/learn/cross_validation.h"

namespace hsm::learn {

HogModel HogModel::Train(const HogData& d, std::span<const int> rows, bool subclasses,
                         const LinearSvmOptions& o, int calibration_folds, uint64_t seed) {
  HogModel m;
  m.labels = d.labels;
  m.subclasses = subclasses;
  m.hog = d.hog;
  const int k = d.labels.size();
  std::vector<int> all;
  if (rows.empty()) {
    all.resize(d.samples.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    rows = all;
  }
  const int segments = subclasses ? d.segments : 1;
  m.segments = segments;
  std::vector<int> class_of(static_cast<size_t>(segments) * k);
  for (size_t s = 0; s < class_of.size(); ++s) class_of[s] = static_cast<int>(s) % k;
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  x.reserve(rows.size());
  y.reserve(rows.size());
  for (int r : rows) {
    const HogSample& s = d.samples[r];
    x.push_back(s.hog);
    y.push_back(subclasses ? Subclass(s, k) : s.context);
  }
  const bool calibrate = calibration_folds >= 2 && rows.size() >= 2;
  m.svm = LinearSvm::Train(x, y, class_of, k, o, !calibrate);
  if (calibrate) {
    // Held-out class scores for the temperature.
    std::vector<int> ctx;
    std::vector<std::string> who;
    for (int r : rows) {
      ctx.push_back(d.samples[r].context);
      who.push_back(d.views[d.samples[r].view].person);
    }
    std::vector<std::vector<double>> scores;
    std::vector<int> truth;
    for (const Fold& f : InnerFolds(ctx, who, calibration_folds, seed)) {
      std::vector<std::vector<float>> xt;
      std::vector<int> yt;
      for (int i : f.train) {
        xt.push_back(x[i]);
        yt.push_back(y[i]);
      }
      const LinearSvm inner = LinearSvm::Train(xt, yt, class_of, k, o, false);
      for (int i : f.test) {
        scores.push_back(inner.ClassScores(x[i]));
        truth.push_back(ctx[i]);
      }
    }
    m.svm.Calibrate(scores, truth);
  }
  return m;
}

void HogModel::Probabilities(std::span<const float> hog_features, std::span<double> out) const {
  svm.Probabilities(hog_features, out);
}

Json HogModel::ToJson() const {
  return {{"format", "hsm.hog-model"}, {"version", 1},
          {"labels", labels.names()},  {"segments", segments},
          {"subclasses", subclasses},  {"hog", hog.ToJson()},
          {"svm", svm.ToJson()}};
}

HogModel HogModel::FromJson(const Json& j) {
  HogModel m;
  try {
    HSM_CHECK(j.at("format") == "hsm.hog-model" && j.at("version") == 1, DataError,
              "not an hsm.hog-model version 1 file");
    m.labels = LabelSet(j.at("labels").get<std::vector<std::string>>());
    m.segments = j.at("segments").get<int>();
    m.subclasses = j.at("subclasses").get<bool>();
    m.hog = perception::HogOptions::FromJson(j.at("hog"));
    m.svm = LinearSvm::FromJson(j.at("svm"));
  } catch (const Json::exception& e) {
    throw DataError(std::string("HOG model: ").append(e.what()));
  }
  HSM_CHECK(m.svm.classes() == m.labels.size(), DataError, "HOG model: ", m.svm.classes(),
            " classes but ", m.labels.size(), " labels");
  HSM_CHECK(m.svm.dim() == m.hog.Dim(), DataError, "HOG model: ", m.svm.dim(),
            " weights per subclass, its HOG options give ", m.hog.Dim(), " features");
  return m;
}

HogModel HogModel::FromJsonFile(const std::string& path) {
  try {
    return FromJson(ReadJsonFile(path));
  } catch (const DataError& e) {
    throw DataError(path + ": " + e.what());
  }
}

}  // namespace hsm::learn
