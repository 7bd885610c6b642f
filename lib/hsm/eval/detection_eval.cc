#include "hsm/eval/detection_eval.h"

#include <algorithm>
#include <map>

#include "hsm/perception/depth_human_detection.h"

namespace hsm::eval {

std::vector<TruthPerson> TruthFromMask(const cv::Mat& mask, const cv::Mat& depth_m,
                                       double depth_cut_m, int min_pixels) {
  std::map<int, int> pixels, near;
  std::map<int, cv::Rect> box;
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u) {
      const int id = mask.at<uint8_t>(v, u);
      if (id == 0) continue;
      ++pixels[id];
      const float z = depth_m.at<float>(v, u);
      if (z > 0 && z <= depth_cut_m) ++near[id];
      auto it = box.find(id);
      if (it == box.end())
        box[id] = cv::Rect(u, v, 1, 1);
      else
        it->second |= cv::Rect(u, v, 1, 1);
    }
  std::vector<TruthPerson> out;
  for (const auto& [id, n] : pixels)
    if (n >= min_pixels) out.push_back({id, box[id], near[id] >= min_pixels});
  return out;
}

DetectionMatch MatchDetections(const std::vector<cv::Rect>& detections,
                               const std::vector<TruthPerson>& truth, double iou_threshold) {
  DetectionMatch m;
  m.truth_of.assign(detections.size(), -1);
  m.iou.assign(detections.size(), 0);
  m.truth_matched.assign(truth.size(), 0);
  struct P {
    double iou;
    size_t d, g;
  };
  std::vector<P> pairs;
  for (size_t d = 0; d < detections.size(); ++d)
    for (size_t g = 0; g < truth.size(); ++g) {
      const double iou = perception::BoxIou(detections[d], truth[g].box);
      if (iou >= iou_threshold) pairs.push_back({iou, d, g});
    }
  std::sort(pairs.begin(), pairs.end(), [](const P& a, const P& b) {
    return a.iou != b.iou ? a.iou > b.iou : (a.d != b.d ? a.d < b.d : a.g < b.g);
  });
  for (const P& p : pairs) {
    if (m.truth_of[p.d] >= 0 || m.truth_matched[p.g]) continue;
    m.truth_of[p.d] = static_cast<int>(p.g);
    m.iou[p.d] = p.iou;
    m.truth_matched[p.g] = 1;
  }
  return m;
}

void DetectionScore::AddFrame(size_t num_detections, const std::vector<TruthPerson>& t,
                              const DetectionMatch& match) {
  ++frames;
  detections += static_cast<long long>(num_detections);
  for (size_t g = 0; g < t.size(); ++g) {
    ++truth;
    if (t[g].in_range) ++truth_in_range;
    if (match.truth_matched[g]) {
      ++matched;
      if (t[g].in_range) ++matched_in_range;
    }
  }
}

DetectionScore& DetectionScore::operator+=(const DetectionScore& o) {
  frames += o.frames;
  detections += o.detections;
  truth += o.truth;
  truth_in_range += o.truth_in_range;
  matched += o.matched;
  matched_in_range += o.matched_in_range;
  return *this;
}

Json DetectionScore::ToJson() const {
  return {{"frames", frames},
          {"detections", detections},
          {"truth", truth},
          {"truth_in_range", truth_in_range},
          {"matched", matched},
          {"matched_in_range", matched_in_range},
          {"precision", precision()},
          {"recall", recall()},
          {"recall_in_range", recall_in_range()}};
}

}  // namespace hsm::eval
