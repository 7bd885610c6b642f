#pragma once
// Scoring person detections against ground-truth masks (the person masks `hsm render` writes).
//
// A frame's ground-truth people are the mask ids with at least min_pixels pixels; "in range" are
// those with at least min_pixels pixels of valid depth within the detector's depth cut (the
// thesis' detector only looks that far). Detections and ground truth are matched one to one,
// greedily by box IoU (the mask's bounding box; ties by detection, then truth index), a match
// needing IoU >= iou_threshold. Precision = matched / detections; recall = matched / truth, also
// over the in-range truth.
#include <opencv2/core.hpp>
#include <vector>

#include "hsm/core/json.h"

namespace hsm::eval {

struct TruthPerson {
  int id = 0;    // the mask's person id
  cv::Rect box;  // bounding box of its pixels
  bool in_range = false;
};

// The people of a mask (CV_8UC1, 0 = background) with at least min_pixels pixels, in id order;
// depth_m (CV_32FC1 metres, same size) decides "in range" (0 < z <= depth_cut_m).
std::vector<TruthPerson> TruthFromMask(const cv::Mat& mask, const cv::Mat& depth_m,
                                       double depth_cut_m, int min_pixels);

struct DetectionMatch {
  std::vector<int> truth_of;        // per detection: index into the truth, -1 unmatched
  std::vector<double> iou;          // per detection: IoU with its match (0 unmatched)
  std::vector<char> truth_matched;  // per ground-truth person
};
DetectionMatch MatchDetections(const std::vector<cv::Rect>& detections,
                               const std::vector<TruthPerson>& truth, double iou_threshold);

struct DetectionScore {
  long long frames = 0, detections = 0, truth = 0, truth_in_range = 0;
  long long matched = 0, matched_in_range = 0;
  // Adds one frame: its detections, ground truth and their match.
  void AddFrame(size_t num_detections, const std::vector<TruthPerson>& truth,
                const DetectionMatch& match);
  DetectionScore& operator+=(const DetectionScore& o);
  double precision() const { return detections > 0 ? double(matched) / detections : 1.0; }
  double recall() const { return truth > 0 ? double(matched) / truth : 1.0; }
  double recall_in_range() const {
    return truth_in_range > 0 ? double(matched_in_range) / truth_in_range : 1.0;
  }
  Json ToJson() const;
};

}  // namespace hsm::eval
