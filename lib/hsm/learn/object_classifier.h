#pragma once
// An object category classifier (thesis §2.3.1, §4.1.1.1): descriptor blocks (HSSD, depth and
// intensity HSSL from learn/object_descriptor.h, VFH from perception/vfh.h), each scaled to unit
// length, weighted (equal, or by ChooseBlockWeights) and concatenated, then a linear SVM
// (liblinear, one-vs-rest; learn/linear_svm.h) whose softmax temperature is fitted on held-out
// scores: calibration_folds inner folds that hold out whole groups (instances, scenes) when the
// views have groups, so a confidence says how often the class is right on objects the model has not
// seen.
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/io/pcd.h"
#include "hsm/learn/linear_svm.h"
#include "hsm/learn/object_descriptor.h"
#include "hsm/perception/vfh.h"

namespace hsm::learn {

// The learned channels a list of blocks ("hssd", "depth", "intensity", "vfh") needs, in
// channel order; ConfigError on an unknown or repeated block or an empty list.
std::vector<ObjectChannel> ChannelsOfBlocks(const std::vector<std::string>& blocks);

// The blocks of a view in `blocks` order, each scaled to unit length.
std::vector<std::vector<float>> BlockFeatures(const io::PointCloud& view, const std::string& name,
                                              const std::vector<std::string>& blocks,
                                              const ObjectDescriptor& descriptor,
                                              const perception::VfhOptions& vfh);
// Blocks concatenated, block b times weights[b] (empty weights: every weight 1).
std::vector<float> WeightedConcat(std::span<const std::vector<float>> blocks,
                                  std::span<const double> weights);

// How a combination's blocks are weighted before the SVM. kEqual: every block unit length, as
// the thesis concatenates them. kInnerCv: the weights chosen on the training views alone, by
// ChooseBlockWeights (a weak block does not drown a strong one).
enum class BlockWeighting { kEqual, kInnerCv };
BlockWeighting ParseBlockWeighting(const std::string& s);  // "equal", "inner-cv"; ConfigError
std::string_view BlockWeightingName(BlockWeighting w);

// The weights of one combination's blocks: every weight from {0.25, 0.5, 1}, the largest 1, the
// setting whose linear SVM is right on the most held-out views of `folds` inner folds (whole
// groups held out when there are groups: InnerFolds); equal weights unless another setting is
// right on more. views[i][b]: block b of view i (unit length). One block: {1}.
std::vector<double> ChooseBlockWeights(std::span<const std::vector<std::vector<float>>> views,
                                       std::span<const int> labels,
                                       std::span<const std::string> groups, int classes,
                                       const LinearSvmOptions& svm, int folds = 3, int threads = 1);

struct ObjectClassifier {
  std::vector<std::string> categories;
  std::vector<std::string> blocks;
  std::vector<double> weights;  // one per block (all 1 with kEqual; ChooseBlockWeights)
  ObjectDescriptor descriptor;  // the learned channels' dictionaries (none for VFH alone)
  perception::VfhOptions vfh;
  LinearSvm svm;

  // Learns the dictionaries and the SVM from views (labels[i]: index into categories; every
  // category must have a view). progress(done, total) over learning and features.
  static ObjectClassifier Train(std::span<const io::PointCloud* const> views,
                                std::span<const std::string> names, std::span<const int> labels,
                                const std::vector<std::string>& categories,
                                const std::vector<std::string>& blocks,
                                const ObjectDescriptorOptions& descriptor,
                                const perception::VfhOptions& vfh, const LinearSvmOptions& svm,
                                int threads = 1, const std::function<void(int, int)>& progress = {},
                                std::span<const std::string> groups = {}, int calibration_folds = 3,
                                BlockWeighting weighting = BlockWeighting::kEqual);

  std::vector<float> Features(const io::PointCloud& view, const std::string& name) const;
  // The category index; probabilities (one per category) when `p` is given.
  int Predict(const io::PointCloud& view, const std::string& name,
              std::vector<double>* p = nullptr) const;

  // {"format": "hsm.object-model", "version": 1, "categories", "blocks", "weights",
  //  "descriptor", "vfh", "svm"} ("weights" absent in older models: every weight 1)
  Json ToJson() const;
  static ObjectClassifier FromJson(const Json& j);  // DataError on a bad layout
};

}  // namespace hsm::learn
