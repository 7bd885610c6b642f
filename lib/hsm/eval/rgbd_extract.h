#pragma once
// `hsm extract rgbd`: depth human detection and tracking over a TUM RGB-D sequence, scored
// against the renderer's person masks when the sequence has them (<dir>/mask/<timestamp>.png,
// as `hsm render` writes).
//
// Scoring: a frame's ground-truth people are the mask ids with at least min_truth_pixels pixels;
// "in range" are those with at least min_truth_pixels pixels of valid depth within the
// detector's depth cut (the thesis' detector only looks that far). Detections and ground truth
// are matched one to one, greedily by box IoU (the mask's bounding box), a match needing IoU >=
// iou_threshold (0.5). Precision = matched / detections; recall = matched / truth, also over the
// in-range truth.
//
// Features (skeleton-free): every detection's HOG vector (perception/hog_features.h, the model's
// HOG options when a model is given); with a HOG model (hsm train hog) also its context
// distribution P(context | HOG), the evidence `hsm extract rgbd` writes as observation logs.
#include <optional>
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/eval/hog_eval.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/perception/depth_human_detection.h"

namespace hsm::eval {

struct RgbdExtractOptions {
  perception::HumanDetectionOptions detection;
  perception::TrackerOptions tracking;
  perception::HogOptions hog;       // HOG of every detection (a model's own options win)
  const HogModel* model = nullptr;  // context distributions when set
  bool skip_bad = false;            // skip and count bad frames instead of stopping
  int min_truth_pixels = 800;       // a mask id smaller than this is not a person to find
  double iou_threshold = 0.5;
  void Check() const;
};

struct DetectionScore {
  long long frames = 0, detections = 0, truth = 0, truth_in_range = 0;
  long long matched = 0, matched_in_range = 0;
  double precision() const { return detections > 0 ? double(matched) / detections : 1.0; }
  double recall() const { return truth > 0 ? double(matched) / truth : 1.0; }
  double recall_in_range() const {
    return truth_in_range > 0 ? double(matched_in_range) / truth_in_range : 1.0;
  }
  Json ToJson() const;
};

struct RgbdDetectionFeatures {
  double t = 0;
  int track = 0;
  double head_height_m = 0, speed_m_s = 0;
  std::optional<int> truth;  // the renderer's person id, when matched
  std::vector<float> hog;
  std::vector<double> p;  // P(context) with a model, else empty
};

struct RgbdExtractResult {
  std::vector<Json> frames;  // one record per loaded frame (detections with track and speed)
  std::vector<RgbdDetectionFeatures> features;  // one per detection, in frame order
  io::FrameScan scan;
  std::optional<DetectionScore> score;  // when the sequence has masks
  int tracks = 0;
  double detect_seconds = 0;  // time in DetectHumans alone
  double hog_seconds = 0;     // time in HOG (and the model)
};

// The renderer's mask of frame i (<dir>/mask/<rgb timestamp %.6f>.png: 0 background, person
// ids 1, 2, ...), nullopt when the sequence has none; DataError when it is not an 8-bit
// single-channel PNG of `size`.
std::optional<cv::Mat> LoadRenderMask(const io::RgbdSequence& seq, size_t i, cv::Size size);

RgbdExtractResult ExtractRgbd(const io::RgbdSequence& seq, const RgbdExtractOptions& o);

}  // namespace hsm::eval
