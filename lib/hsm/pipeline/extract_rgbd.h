#pragma once
// hsm extract rgbd: depth human detection and tracking (thesis §4.1.2.2) over TUM RGB-D
// sequences, with precision / recall against the renderer's masks when present.
// Each sequence is scored against the renderer's person masks when it has them
// (<dir>/mask/<timestamp>.png, as `hsm render` writes): eval/detection_eval.h, with
// min_truth_pixels, iou_threshold and the detector's depth cut.
//
// Features (skeleton-free): every detection's HOG vector (perception/hog_features.h, the model's
// HOG options when a model is given); with a HOG model (hsm train hog) also its context
// distribution P(context | HOG), the evidence `hsm extract rgbd` writes as observation logs.
#include <optional>
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/eval/detection_eval.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/learn/hog_classifier.h"
#include "hsm/perception/depth_human_detection.h"
#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct RgbdSequenceOptions {
  perception::HumanDetectionOptions detection;
  perception::TrackerOptions tracking;
  perception::HogOptions hog;              // HOG of every detection (a model's own options win)
  const learn::HogModel* model = nullptr;  // context distributions when set
  bool skip_bad = false;                   // skip and count bad frames instead of stopping
  int min_truth_pixels = 800;              // a mask id smaller than this is not a person to find
  double iou_threshold = 0.5;
  void Check() const;
};

struct RgbdDetectionFeatures {
  double t = 0;
  int track = 0;
  double head_height_m = 0, speed_m_s = 0;
  std::optional<int> truth;  // the renderer's person id, when matched
  std::vector<float> hog;
  std::vector<double> p;  // P(context) with a model, else empty
};

struct RgbdSequenceResult {
  std::vector<Json> frames;  // one record per loaded frame (detections with track and speed)
  std::vector<RgbdDetectionFeatures> features;  // one per detection, in frame order
  io::FrameScan scan;
  std::optional<eval::DetectionScore> score;  // when the sequence has masks
  int tracks = 0;
  double detect_seconds = 0;  // time in DetectHumans alone
  double hog_seconds = 0;     // time in HOG (and the model)
};

RgbdSequenceResult ExtractRgbdSequence(const io::RgbdSequence& seq, const RgbdSequenceOptions& o);

struct ExtractRgbdOptions {
  RunOptions run;                   // the common flags the command takes
  std::vector<std::string> inputs;  // <inputs>: sequence folders
  // --bag: a ROS 1 bag, one more sequence after the folders' (io::OpenRgbdBag), with its
  // --depth-topic, --rgb-topic and --camera-info-topic
  std::string bag;
  io::RgbdBagTopics topics;
  bool skip_bad = false;       // --skip-bad: skip and count bad frames instead of stopping
  std::string model;           // --model: HOG model of hsm train hog: write context evidence
  std::string place = "rgbd";  // --place: the evidence records' place
  // --mapping: activity -> context mapping: ground truth of the evidence from the renderer's
  // skeleton.jsonl
  std::string mapping;
  double start = 0;  // --start: seconds added to the frames' times in the evidence
  // --back-to-back: lay the sequences' evidence end to end in time (1 s apart) instead of at their
  // own times (rendered views all start at 0)
  bool back_to_back = false;
};

// Runs `hsm extract rgbd` (docs/commands/rgbd.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunExtractRgbd(const ExtractRgbdOptions& o);

}  // namespace hsm::pipeline
