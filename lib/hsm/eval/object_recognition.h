#pragma once
// Object recognition by category (thesis §4.1.1.1, Table 4-1): every descriptor of
// learn/object_descriptor.h and its combinations, and VFH (perception/vfh.h), each with a linear
// SVM (liblinear, one-vs-rest), accuracy mean +- std over trials that hold out whole groups.
//
// Protocol: a trial holds out `hold_out` groups of every category (a group: an object instance
// in the Washington set, so one instance per category is the set's own protocol, "randomly leave
// an object out from each category ... train on all views of the remaining objects"; a scene in
// mOSD) and trains on the rest. The dictionaries are learned in every trial from its training
// views only, so no test view shapes the code words. Trials draw their groups from one seeded
// stream; a category with fewer than hold_out + 1 groups is an error.
#include <functional>
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/io/pcd.h"
#include "hsm/learn/linear_svm.h"
#include "hsm/learn/metrics.h"
#include "hsm/learn/object_classifier.h"
#include "hsm/perception/vfh.h"

namespace hsm::eval {

struct RecognitionView {
  std::string name;      // file or scene/object, for errors and reports
  std::string category;  // the class
  std::string group;     // instance or scene: held out as a whole
  io::PointCloud cloud;  // organised crop, label = the object's mask
};

struct RecognitionSet {
  std::string title;
  std::vector<std::string> categories;  // sorted
  std::vector<RecognitionView> views;
  std::vector<int> Labels() const;  // the category index of every view
};

// Every view under a Washington RGB-D Object Dataset folder (io/washington_crop.h): category and
// instance from the names, group = instance. progress(done, total).
RecognitionSet LoadWashingtonSet(const std::string& root,
                                 const std::function<void(int, int)>& progress = {});

// The objects of mOSD learn scenes (learn<N>.pcd) by shape, from the scene groups of the data's
// README: learn0-16 (boxes) and learn17-24 (stacked boxes) "box", learn33-44 (cylindric objects:
// bowls, mugs, tins, a round box) "cylinder"; the occluded scenes (learn25-32) hold both and no
// per-object shape, so they are left out. Each object (its parts merged) becomes a crop: its
// pixels' box, `margin_px` wider on each side, label 1 on its points; group = the scene.
// DataError when no scene of either shape is found.
RecognitionSet LoadMosdShapeSet(const std::string& dir, int margin_px = 8,
                                const std::function<void(int, int)>& progress = {});

// A multi-class set rendered from meshes (io/mesh.h) with the Kinect-like renderer of hsm render
// (sim/rgbd_render.h: disparity noise and quantisation, dropouts at depth edges): each mesh
// stands on a floor plane, turned by a random yaw and scaled by a random factor in
// [1 - scale_jitter, 1 + scale_jitter], seen by a 640 x 480 camera from distance_m at every
// elevation (as the Washington turntable's three camera heights) and `azimuths` directions
// around it, looking at its centre; a view is the crop of the object's pixels with depth
// (margin_px wider), label 1 on them. Category = the mesh's model folder; group = category and
// elevation, so holding out one group per category holds out a camera height (view-held-out).
// One instance per category: a category test here is an instance test. Meshes whose largest
// extent exceeds max_extent_m (furniture) are left out with a warning; one under 1 cm or over
// 5 m is not in metres and is a DataError naming the file; a view whose object has fewer than 50
// pixels with depth is skipped and counted.
struct MeshSetOptions {
  std::vector<double> elevations_deg = {30, 45, 60};
  int azimuths = 12;
  double distance_m = 0.8;
  double scale_jitter = 0.1;
  double max_extent_m = 0.6;
  int margin_px = 8;
  uint64_t seed = 1;
  void Check() const;
};
struct MeshModel {
  std::string category, path;
};
// Every *.obj and *.dae below root (sorted); category = the folder holding the file, or its
// parent when that folder is named "meshes" (Gazebo's layout). DataError when there is none.
std::vector<MeshModel> FindMeshes(const std::string& root);
// warnings: meshes left out, textures missing, views skipped.
RecognitionSet RenderMeshSet(const std::vector<MeshModel>& meshes, const MeshSetOptions& o,
                             std::vector<std::string>* warnings,
                             const std::function<void(int, int)>& progress = {});

// The rows of Table 4-1, in its order: each a name and the blocks it concatenates ("vfh" or a
// learn::ObjectChannelName).
struct FeatureSet {
  std::string name;
  std::vector<std::string> blocks;
};
// Table 4-1's seven rows; without colour, the rows using intensity are left out.
std::vector<FeatureSet> Table41FeatureSets(bool with_intensity = true);

struct RecognitionOptions {
  learn::ObjectDescriptorOptions descriptor;
  perception::VfhOptions vfh;
  learn::LinearSvmOptions svm;
  int trials = 10;
  int hold_out = 1;  // groups of every category per trial
  uint64_t seed = 1;
  int threads = 1;
  // How a combination row weights its blocks: equal, as the thesis concatenates them, or chosen
  // per trial on its training views alone (inner folds over their groups).
  learn::BlockWeighting weighting = learn::BlockWeighting::kEqual;
  void Check() const;
};

struct FeatureResult {
  FeatureSet features;
  std::vector<double> accuracy;              // per trial
  learn::ConfusionMatrix pooled;             // every trial's test views
  std::vector<std::vector<double>> weights;  // per trial, the blocks' weights
  Json ToJson(const std::vector<std::string>& categories) const;
};

struct RecognitionReport {
  std::string title;
  std::vector<std::string> categories;
  int views = 0, groups = 0;
  std::vector<std::vector<std::string>> held_out;  // per trial, the held-out groups
  std::vector<FeatureResult> rows;
  // Timing (seconds or milliseconds as named), medians over views / trials.
  double dictionary_s = 0;                               // learning all dictionaries of one trial
  double vfh_ms = 0;                                     // one view's VFH
  std::vector<std::pair<std::string, double>> block_ms;  // one view's block, per channel
  double svm_ms = 0;  // one prediction of the largest combination
  Json ToJson() const;
  std::string Markdown() const;  // Table 4-1's layout: feature, accuracy (%) mean +- std
};

// progress(done, total) over trials x (learning + views).
RecognitionReport RunRecognitionProtocol(const RecognitionSet& set, const RecognitionOptions& o,
                                         const std::function<void(int, int)>& progress = {});

}  // namespace hsm::eval
