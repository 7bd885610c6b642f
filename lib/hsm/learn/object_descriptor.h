#pragma once
// The object descriptors of thesis §2.3.1: HSSD (sparse codes of spin images) and depth and
// intensity HSSL (sparse codes of image patches), each one block of a view's feature vector.
//
// A channel's map (perception/object_channels.h: whitened depth or intensity image, or the grid
// of spin images) is cut into signals: every patch_px x patch_px window of the image maps (step
// patch_step; thesis: 8 x 8, step 1), every spin image of the spin map (16 x 16 = 256 values:
// the first layer of §4.1.1.1's HSSD codes "spin images at every point"). Each signal is coded
// over the channel's learned dictionary (learn/sparse_coding.h; 64 atoms), and the codes are
// max-pooled, z = max |s| (eq. 2.10), over a spatial pyramid of the map, 1 x 1, 2 x 2 and
// 4 x 4 cells (§2.3.1.3: 21 cells), concatenated and scaled to unit length. Combinations are
// the blocks side by side (§4.1.1.1: "combined ... by concatenating the feature vectors").
//
// With layers 2, §4.1.1.1's second layer takes the place of the first's pyramid: the first
// layer's codes |s| on the grid of signal positions are max-pooled in non-overlapping
// layer2_pool x layer2_pool windows (thesis 4; fewer when that would leave under 12 cells
// across, as on the 24-cell spin map), every layer2_group x layer2_group window of pooled cells
// (thesis 4, stride 1) is one signal of group^2 x 64 values, projected by PCA onto layer2_dims
// (thesis 96) components, coded over a second dictionary of layer2_atoms words (thesis 128 for
// HSSD, 2,048 for images) and max-pooled over the same pyramid; the PCA and the dictionary are
// learned from the training views' first-layer codes.
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/io/pcd.h"
#include "hsm/learn/sparse_coding.h"
#include "hsm/perception/object_channels.h"

namespace hsm::learn {

enum class ObjectChannel { kSpin, kDepth, kIntensity };
// "hssd", "depth", "intensity" (the descriptor names of Table 4-1: HSSD, Depth HSSL, Intensity
// HSSL).
std::string_view ObjectChannelName(ObjectChannel c);
ObjectChannel ParseObjectChannel(std::string_view s);  // ConfigError on another name

struct ObjectDescriptorOptions {
  perception::ObjectChannelOptions maps;
  SparseCodingOptions coding;
  int patch_px = 8;            // image patches' side (thesis 8)
  int patch_step = 1;          // between image patches (thesis 1)
  int pyramid_levels = 3;      // 1 x 1, 2 x 2, 4 x 4
  int patches_per_view = 200;  // signals of one view that dictionary learning samples
  int layers = 1;              // 1, or 2: the second layer above
  int layer2_pool = 4;
  int layer2_group = 4;
  int layer2_dims = 96;
  int layer2_atoms = 128;
  void Check() const;  // ConfigError naming recognition.<key>
  Json ToJson() const;
  static ObjectDescriptorOptions FromJson(const Json& j);
};

// Scales v to unit length (a zero vector stays zero).
void ScaleToUnitLength(std::vector<float>* v);

// The map of one channel of a view (DataError naming `name` on an unusable view).
perception::ChannelMap ObjectChannelMap(const io::PointCloud& view, ObjectChannel c,
                                        const perception::ObjectChannelOptions& o,
                                        const std::string& name);

// The progress steps of ObjectDescriptor::Learn: every view's maps and every dictionary, per
// layer.
int LearningSteps(int views, int channels, int layers);

class ObjectDescriptor {
 public:
  ObjectDescriptor() = default;
  // Learns one dictionary per channel from the views' signals (patches_per_view evenly spaced
  // signals of each view, then a random coding.max_samples of them). names[i] names views[i] in
  // errors. progress(done, total) after every view's maps and every dictionary.
  static ObjectDescriptor Learn(std::span<const io::PointCloud* const> views,
                                std::span<const std::string> names,
                                const std::vector<ObjectChannel>& channels,
                                const ObjectDescriptorOptions& o,
                                const std::function<void(int, int)>& progress = {});

  const ObjectDescriptorOptions& options() const { return options_; }
  const std::vector<ObjectChannel>& channels() const { return channels_; }
  const Dictionary& dictionary(ObjectChannel c) const;  // ConfigError when not learned
  int BlockSize() const;                                // values per channel block

  // One channel's block (BlockSize() values, unit length, or zero when no signal was coded).
  std::vector<float> Block(const io::PointCloud& view, ObjectChannel c,
                           const std::string& name) const;
  // Pools the codes of a map's signals (the part of Block after the map).
  std::vector<float> Pool(const perception::ChannelMap& map, ObjectChannel c) const;
  // The second layer's signals of a map (projected, one per column), with their centres.
  Eigen::MatrixXf SecondLayerSignals(const perception::ChannelMap& map, ObjectChannel c,
                                     std::vector<float>* centres) const;
  // Every channel's block, in channels() order, concatenated.
  std::vector<float> Compute(const io::PointCloud& view, const std::string& name) const;

  // {"format": "hsm.object-descriptor", "version": 1, "options", "channels",
  //  "dictionaries": [hsm.dictionary per channel], with layers 2 "layer2": per channel
  //  {"mean", "projection" (row after row), "dictionary"}}
  Json ToJson() const;
  static ObjectDescriptor FromJson(const Json& j);

 private:
  ObjectDescriptorOptions options_;
  std::vector<ObjectChannel> channels_;
  std::vector<Dictionary> dictionaries_;  // per channel
  struct Layer2 {
    Eigen::VectorXf mean;        // of the grouped first-layer codes
    Eigen::MatrixXf projection;  // layer2_dims x their size: the leading principal axes
    Dictionary dictionary;
  };
  std::vector<Layer2> layer2_;  // per channel, with layers 2
  size_t Index(ObjectChannel c) const;
  // The second layer's PCA and dictionaries from the views' first-layer codes (the first
  // layer learned); progress continues from `done` of `total`.
  void LearnSecondLayer(std::span<const io::PointCloud* const> views,
                        std::span<const std::string> names,
                        const std::function<void(int, int)>& progress, int done, int total);
  // The raw second-layer signals of a map: g x g windows of pooled first-layer codes.
  Eigen::MatrixXf GroupedFirstLayer(const perception::ChannelMap& map, ObjectChannel c,
                                    std::vector<float>* centres) const;
  // A map's first-layer codes |s| on the grid of signal positions (atoms values per position,
  // zero where no signal), pooled in windows as the second layer does; *w x *h pooled cells.
  std::vector<float> PooledFirstLayer(const perception::ChannelMap& map, ObjectChannel c, int* w,
                                      int* h) const;
  // Codes the columns of x over dict and max-pools them into a pyramid block (unit length).
  std::vector<float> PyramidPool(const Dictionary& dict, const Eigen::MatrixXf& x,
                                 const std::vector<float>& centres) const;
};

// The signals (one per column) of a map: patch windows of an image map, cells of the spin map;
// centres (x, y in [0, 1)) for pooling when `centres` is given. `max_signals` > 0: an even
// subsample of at most that many.
// `positions` (when given): each signal's position on the grid of origins (x + y * grid width,
// the grid's size in *grid_w x *grid_h).
Eigen::MatrixXf MapSignals(const perception::ChannelMap& map, ObjectChannel c,
                           const ObjectDescriptorOptions& o, std::vector<float>* centres,
                           int max_signals = 0, std::vector<int>* positions = nullptr,
                           int* grid_w = nullptr, int* grid_h = nullptr);

}  // namespace hsm::learn
