#include "hsm/learn/object_classifier.h"

#include <algorithm>
#include <cmath>

#include "hsm/core/error.h"
#include "hsm/learn/cross_validation.h"
#include "hsm/learn/parallel.h"

namespace hsm::learn {

namespace {

// A fold's linear SVM, trained on its training views (x, labels), and which classes it saw.
struct FoldModel {
  LinearSvm svm;
  std::vector<char> present;  // per class
};
FoldModel TrainFold(const Fold& f, const std::vector<std::vector<float>>& x,
                    std::span<const int> labels, int classes, const LinearSvmOptions& svm) {
  std::vector<std::vector<float>> xt;
  std::vector<int> yt, identity(static_cast<size_t>(classes));
  for (int c = 0; c < classes; ++c) identity[c] = c;
  FoldModel m{{}, std::vector<char>(static_cast<size_t>(classes), 0)};
  for (int i : f.train) {
    xt.push_back(x[static_cast<size_t>(i)]);
    yt.push_back(labels[static_cast<size_t>(i)]);
    m.present[static_cast<size_t>(yt.back())] = 1;
  }
  m.svm = LinearSvm::Train(xt, yt, identity, classes, svm, false);
  return m;
}

}  // namespace

std::vector<ObjectChannel> ChannelsOfBlocks(const std::vector<std::string>& blocks) {
  if (blocks.empty()) throw ConfigError("objects: no descriptor block");
  std::vector<ObjectChannel> out;
  for (size_t i = 0; i < blocks.size(); ++i) {
    if (std::find(blocks.begin(), blocks.begin() + i, blocks[i]) != blocks.begin() + i) {
      throw ConfigError("objects: descriptor block '" + blocks[i] + "' given twice");
    }
    if (blocks[i] == "vfh") continue;
    out.push_back(ParseObjectChannel(blocks[i]));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::vector<float>> BlockFeatures(const io::PointCloud& view, const std::string& name,
                                              const std::vector<std::string>& blocks,
                                              const ObjectDescriptor& descriptor,
                                              const perception::VfhOptions& vfh) {
  std::vector<std::vector<float>> out;
  for (const auto& b : blocks) {
    out.push_back(b == "vfh" ? perception::ComputeVfh(view, vfh, name)
                             : descriptor.Block(view, ParseObjectChannel(b), name));
    ScaleToUnitLength(&out.back());
  }
  return out;
}

std::vector<float> WeightedConcat(std::span<const std::vector<float>> blocks,
                                  std::span<const double> weights) {
  std::vector<float> out;
  for (size_t b = 0; b < blocks.size(); ++b) {
    const float w = weights.empty() ? 1.0f : static_cast<float>(weights[b]);
    for (float v : blocks[b]) out.push_back(w * v);
  }
  return out;
}

BlockWeighting ParseBlockWeighting(const std::string& s) {
  if (s == "equal") return BlockWeighting::kEqual;
  if (s == "inner-cv") return BlockWeighting::kInnerCv;
  throw ConfigError("block weighting must be equal or inner-cv, got '" + s + "'");
}

std::string_view BlockWeightingName(BlockWeighting w) {
  return w == BlockWeighting::kEqual ? "equal" : "inner-cv";
}

std::vector<double> ChooseBlockWeights(std::span<const std::vector<std::vector<float>>> views,
                                       std::span<const int> labels,
                                       std::span<const std::string> groups, int classes,
                                       const LinearSvmOptions& svm, int folds, int threads) {
  HSM_CHECK(!views.empty() && views.size() == labels.size(), DataError,
            "block weights: one label per view, and views");
  const size_t nb = views[0].size();
  if (nb < 2) return std::vector<double>(nb, 1.0);
  // Every setting of {0.25, 0.5, 1}^nb whose largest weight is 1, equal weights first.
  std::vector<std::vector<double>> grid{std::vector<double>(nb, 1.0)};
  const double levels[3] = {0.25, 0.5, 1};
  std::vector<int> digit(nb, 0);
  for (bool more = true; more;) {
    std::vector<double> w(nb);
    for (size_t b = 0; b < nb; ++b) w[b] = levels[digit[b]];
    if (*std::max_element(w.begin(), w.end()) == 1 && w != grid[0]) grid.push_back(w);
    more = false;
    for (size_t b = 0; b < nb && !more; ++b) {
      if (++digit[b] < 3)
        more = true;
      else
        digit[b] = 0;
    }
  }
  const std::vector<Fold> inner = InnerFolds(labels, groups, folds, 1);
  std::vector<int> right(grid.size(), 0);
  ParallelFor(static_cast<int>(grid.size()), threads, [&](int g) {
    // Every view under this setting, once for all folds.
    std::vector<std::vector<float>> x(views.size());
    for (size_t i = 0; i < views.size(); ++i) x[i] = WeightedConcat(views[i], grid[g]);
    for (const Fold& f : inner) {
      const FoldModel m = TrainFold(f, x, labels, classes, svm);
      if (std::count(m.present.begin(), m.present.end(), 1) < 2) continue;
      for (int i : f.test) {
        right[g] += m.svm.Predict(x[static_cast<size_t>(i)]) == labels[static_cast<size_t>(i)];
      }
    }
  });
  // The first of the best: equal weights unless another setting is right more often.
  return grid[static_cast<size_t>(std::max_element(right.begin(), right.end()) - right.begin())];
}

ObjectClassifier ObjectClassifier::Train(
    std::span<const io::PointCloud* const> views, std::span<const std::string> names,
    std::span<const int> labels, const std::vector<std::string>& categories,
    const std::vector<std::string>& blocks, const ObjectDescriptorOptions& descriptor,
    const perception::VfhOptions& vfh, const LinearSvmOptions& svm, int threads,
    const std::function<void(int, int)>& progress, std::span<const std::string> groups,
    int calibration_folds, BlockWeighting weighting) {
  HSM_CHECK(views.size() == names.size() && views.size() == labels.size(), DataError,
            "object classifier: views, names and labels differ in number");
  HSM_CHECK(groups.empty() || groups.size() == views.size(), DataError,
            "object classifier: one group per view, or none");
  HSM_CHECK(categories.size() >= 2, DataError, "object classifier: needs two categories or more");
  ObjectClassifier m;
  m.categories = categories;
  m.blocks = blocks;
  m.vfh = vfh;
  const auto channels = ChannelsOfBlocks(blocks);
  const int n = static_cast<int>(views.size());
  const int total =
      (channels.empty() ? 0
                        : LearningSteps(n, static_cast<int>(channels.size()), descriptor.layers)) +
      n;
  if (!channels.empty()) {
    // Learning reports against its own total; scaled onto this one's.
    m.descriptor = ObjectDescriptor::Learn(views, names, channels, descriptor, [&](int done, int) {
      if (progress) progress(done, total);
    });
  }
  std::vector<std::vector<std::vector<float>>> per_block(static_cast<size_t>(n));
  const int base = total - n;
  ParallelFor(n, threads, [&](int i) {
    per_block[i] = BlockFeatures(*views[i], names[i], blocks, m.descriptor, vfh);
  });
  if (progress) progress(base + n, total);
  m.weights.assign(blocks.size(), 1.0);
  if (weighting == BlockWeighting::kInnerCv && blocks.size() > 1) {
    m.weights = ChooseBlockWeights(per_block, labels, groups, static_cast<int>(categories.size()),
                                   svm, std::max(2, calibration_folds), threads);
  }
  std::vector<std::vector<float>> x(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) x[i] = WeightedConcat(per_block[i], m.weights);
  std::vector<int> identity(categories.size());
  for (size_t c = 0; c < categories.size(); ++c) identity[c] = static_cast<int>(c);
  const int k = static_cast<int>(categories.size());
  m.svm = LinearSvm::Train(x, labels, identity, k, svm, calibration_folds < 2);
  if (calibration_folds >= 2) {
    // The temperature from held-out scores; a held-out view whose class its fold's training
    // set lacks says nothing about calibration and is left out.
    std::vector<std::vector<double>> scores;
    std::vector<int> truth;
    for (const Fold& f : InnerFolds(labels, groups, calibration_folds, 1)) {
      const FoldModel fold = TrainFold(f, x, labels, k, svm);
      for (int i : f.test) {
        if (!fold.present[static_cast<size_t>(labels[static_cast<size_t>(i)])]) continue;
        scores.push_back(fold.svm.ClassScores(x[static_cast<size_t>(i)]));
        truth.push_back(labels[static_cast<size_t>(i)]);
      }
    }
    if (!truth.empty()) m.svm.Calibrate(scores, truth);
  }
  return m;
}

std::vector<float> ObjectClassifier::Features(const io::PointCloud& view,
                                              const std::string& name) const {
  return WeightedConcat(BlockFeatures(view, name, blocks, descriptor, vfh), weights);
}

int ObjectClassifier::Predict(const io::PointCloud& view, const std::string& name,
                              std::vector<double>* p) const {
  const std::vector<float> x = Features(view, name);
  if (p) {
    p->assign(categories.size(), 0.0);
    svm.Probabilities(x, *p);
  }
  return svm.Predict(x);
}

Json ObjectClassifier::ToJson() const {
  Json j = JsonHeader("object-model", 1);
  j["categories"] = categories;
  j["blocks"] = blocks;
  j["weights"] = weights;
  j["descriptor"] = descriptor.ToJson();
  j["vfh"] = vfh.ToJson();
  j["svm"] = svm.ToJson();
  return j;
}

ObjectClassifier ObjectClassifier::FromJson(const Json& j) {
  CheckJsonFormat(j, "object-model", 1, "object model");
  ObjectClassifier m;
  m.categories = j.at("categories").get<std::vector<std::string>>();
  m.blocks = j.at("blocks").get<std::vector<std::string>>();
  const auto channels = ChannelsOfBlocks(m.blocks);
  m.weights = j.contains("weights") ? j.at("weights").get<std::vector<double>>()
                                    : std::vector<double>(m.blocks.size(), 1.0);
  HSM_CHECK(m.weights.size() == m.blocks.size(), DataError, "object model: ", m.weights.size(),
            " weights for ", m.blocks.size(), " blocks");
  for (double w : m.weights)
    HSM_CHECK(std::isfinite(w) && w > 0, DataError, "object model: a block weight of ", w);
  if (!channels.empty()) m.descriptor = ObjectDescriptor::FromJson(j.at("descriptor"));
  for (ObjectChannel c : channels) m.descriptor.dictionary(c);  // present, else ConfigError
  m.vfh = perception::VfhOptions::FromJson(j.at("vfh"));
  m.svm = LinearSvm::FromJson(j.at("svm"));
  HSM_CHECK(m.svm.classes() == static_cast<int>(m.categories.size()), DataError,
            "object model: the SVM's classes differ from its categories");
  return m;
}

}  // namespace hsm::learn
