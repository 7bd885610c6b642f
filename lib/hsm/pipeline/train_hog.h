#pragma once
// hsm train hog: the HOG context classifier of thesis §4.1.2.3 (linear SVM over view-segment x
// context subclasses) on rendered RGB-D data, evaluated leave-one-person-out and leave-frames-out
// beside the skeleton classifier on the same frames, and a final model for hsm extract rgbd.
#include <functional>
#include <string>
#include <vector>

#include "hsm/learn/hog_classifier.h"
#include "hsm/perception/depth_human_detection.h"
#include "hsm/perception/hog_features.h"
#include "hsm/perception/skeleton_features.h"
#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

// The HOG data set of `hsm train hog` from `hsm render`'s output (render.json, one TUM folder per
// sequence and view, with mask/ and skeleton.jsonl): for every frame of every view of a sequence
// whose activity the mapping sends to a context, depth human detection (§4.1.2.2), the detection
// matching the rendered person 1 (box IoU >= min_iou against its mask's box; frames without one
// are counted as missed, not used), its HOG features and the skeleton features of the renderer's
// ground-truth skeleton of that frame (in the camera frame, "up" from the view's pose), so both
// classifiers see the same frames.
struct HogDataOptions {
  perception::HumanDetectionOptions detection;
  perception::HogOptions hog;
  perception::SkeletonFeatureOptions skeleton;
  int segments = 8;       // view-angle segments
  int frame_stride = 1;   // every n-th frame of a view
  double min_iou = 0.5;   // detection vs the rendered person's mask box
  bool skip_bad = false;  // bad frames: skipped and counted, else an error naming the frame
  int threads = 1;        // views loaded in parallel (the result does not depend on it)
  void Check() const;
};

// DataError / IoError naming the file; ConfigError from the mapping. progress(done, views).
learn::HogData LoadHogData(const std::string& render_dir, const std::string& mapping_path,
                           const HogDataOptions& o,
                           const std::function<void(int, int)>& progress = {});

struct TrainHogOptions {
  RunOptions run;                     // the common flags the command takes
  std::vector<std::string> renders;   // <render>...: output folder(s) of hsm render, [NAME=]DIR
  std::vector<std::string> mappings;  // --mapping: activity -> context (one, or one per render)
  std::string protocol = "all";       // --protocol: lopo, lfo, lodo, all or none (final model only)
  std::string channels;      // --channels: HOG on depth, intensity or both (overrides hog:)
  double c = 0;              // --c: the linear SVM's C (overrides hog.c)
  int frame_stride = 0;      // --frame-stride: use every n-th frame of each view
  bool skip_bad = false;     // --skip-bad: skip and count bad frames instead of stopping
  bool no_skeleton = false;  // --no-skeleton: leave the skeleton classifier out
  std::string title;         // --title: data set name for the report and figures
};

// Runs `hsm train hog` (docs/commands/rgbd.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunTrainHog(const TrainHogOptions& o);

}  // namespace hsm::pipeline
