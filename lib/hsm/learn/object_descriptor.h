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
// Not here: §4.1.1.1's second layer (4 x 4 grouping of the pooled first-layer codes, PCA to 96,
// a second dictionary of 128 / 2048 words). docs/results.md has what one layer measures.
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
  void Check() const;          // ConfigError naming recognition.<key>
  Json ToJson() const;
  static ObjectDescriptorOptions FromJson(const Json& j);
};

// Scales v to unit length (a zero vector stays zero).
void ScaleToUnitLength(std::vector<float>* v);

// The map of one channel of a view (DataError naming `name` on an unusable view).
perception::ChannelMap ObjectChannelMap(const io::PointCloud& view, ObjectChannel c,
                                        const perception::ObjectChannelOptions& o,
                                        const std::string& name);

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
  // Every channel's block, in channels() order, concatenated.
  std::vector<float> Compute(const io::PointCloud& view, const std::string& name) const;

  // {"format": "hsm.object-descriptor", "version": 1, "options", "channels",
  //  "dictionaries": [hsm.dictionary per channel]}
  Json ToJson() const;
  static ObjectDescriptor FromJson(const Json& j);

 private:
  ObjectDescriptorOptions options_;
  std::vector<ObjectChannel> channels_;
  std::vector<Dictionary> dictionaries_;  // per channel
};

// The signals (one per column) of a map: patch windows of an image map, cells of the spin map;
// centres (x, y in [0, 1)) for pooling when `centres` is given. `max_signals` > 0: an even
// subsample of at most that many.
Eigen::MatrixXf MapSignals(const perception::ChannelMap& map, ObjectChannel c,
                           const ObjectDescriptorOptions& o, std::vector<float>* centres,
                           int max_signals = 0);

}  // namespace hsm::learn
