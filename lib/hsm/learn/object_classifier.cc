#include "hsm/learn/object_classifier.h"

#include <algorithm>
#include <cmath>

#include "hsm/core/error.h"
#include "hsm/learn/cross_validation.h"
#include "hsm/learn/parallel.h"

namespace hsm::learn {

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

std::vector<float> CombinedFeatures(const io::PointCloud& view, const std::string& name,
                                    const std::vector<std::string>& blocks,
                                    const ObjectDescriptor& descriptor,
                                    const perception::VfhOptions& vfh) {
  std::vector<float> out;
  for (const auto& b : blocks) {
    std::vector<float> v = b == "vfh" ? perception::ComputeVfh(view, vfh, name)
                                      : descriptor.Block(view, ParseObjectChannel(b), name);
    ScaleToUnitLength(&v);
    out.insert(out.end(), v.begin(), v.end());
  }
  return out;
}

ObjectClassifier ObjectClassifier::Train(
    std::span<const io::PointCloud* const> views, std::span<const std::string> names,
    std::span<const int> labels, const std::vector<std::string>& categories,
    const std::vector<std::string>& blocks, const ObjectDescriptorOptions& descriptor,
    const perception::VfhOptions& vfh, const LinearSvmOptions& svm, int threads,
    const std::function<void(int, int)>& progress, std::span<const std::string> groups,
    int calibration_folds) {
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
  const int total = (channels.empty() ? 0 : n + static_cast<int>(channels.size())) + n;
  if (!channels.empty()) {
    // Learning reports against its own total; scaled onto this one's.
    m.descriptor = ObjectDescriptor::Learn(views, names, channels, descriptor, [&](int done, int) {
      if (progress) progress(done, total);
    });
  }
  std::vector<std::vector<float>> x(static_cast<size_t>(n));
  const int base = total - n;
  ParallelFor(n, threads, [&](int i) {
    x[i] = CombinedFeatures(*views[i], names[i], blocks, m.descriptor, vfh);
  });
  if (progress) progress(base + n, total);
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
      std::vector<std::vector<float>> xt;
      std::vector<int> yt;
      std::vector<char> present(static_cast<size_t>(k), 0);
      for (int i : f.train) {
        xt.push_back(x[static_cast<size_t>(i)]);
        yt.push_back(labels[static_cast<size_t>(i)]);
        present[static_cast<size_t>(labels[static_cast<size_t>(i)])] = 1;
      }
      const LinearSvm fold = LinearSvm::Train(xt, yt, identity, k, svm, false);
      for (int i : f.test) {
        if (!present[static_cast<size_t>(labels[static_cast<size_t>(i)])]) continue;
        scores.push_back(fold.ClassScores(x[static_cast<size_t>(i)]));
        truth.push_back(labels[static_cast<size_t>(i)]);
      }
    }
    if (!truth.empty()) m.svm.Calibrate(scores, truth);
  }
  return m;
}

std::vector<float> ObjectClassifier::Features(const io::PointCloud& view,
                                              const std::string& name) const {
  return CombinedFeatures(view, name, blocks, descriptor, vfh);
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
  if (!channels.empty()) m.descriptor = ObjectDescriptor::FromJson(j.at("descriptor"));
  for (ObjectChannel c : channels) m.descriptor.dictionary(c);  // present, else ConfigError
  m.vfh = perception::VfhOptions::FromJson(j.at("vfh"));
  m.svm = LinearSvm::FromJson(j.at("svm"));
  HSM_CHECK(m.svm.classes() == static_cast<int>(m.categories.size()), DataError,
            "object model: the SVM's classes differ from its categories");
  return m;
}

}  // namespace hsm::learn
