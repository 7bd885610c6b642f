#include "hsm/eval/rgbd_extract.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"

namespace hsm::eval {

void RgbdExtractOptions::Check() const {
  detection.Check();
  tracking.Check();
  HSM_CHECK(min_truth_pixels >= 1, ConfigError, "extract.min_truth_pixels must be >= 1, got ",
            min_truth_pixels);
  HSM_CHECK(std::isfinite(iou_threshold) && iou_threshold > 0 && iou_threshold <= 1, ConfigError,
            "extract.iou_threshold must be in (0, 1], got ", iou_threshold);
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

namespace {

struct Truth {
  int id;
  cv::Rect box;
  bool in_range;
};

// The renderer's person ids of the frame, if the sequence has masks.
std::optional<std::vector<Truth>> TruthOf(const io::RgbdSequence& seq, size_t i,
                                          const cv::Mat& depth_m, const RgbdExtractOptions& o) {
  const std::optional<cv::Mat> m = LoadRenderMask(seq, i, depth_m.size());
  if (!m) return std::nullopt;
  const cv::Mat& mask = *m;
  std::map<int, int> pixels, near;
  std::map<int, cv::Rect> box;
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u) {
      const int id = mask.at<uint8_t>(v, u);
      if (id == 0) continue;
      ++pixels[id];
      const float z = depth_m.at<float>(v, u);
      if (z > 0 && z <= o.detection.depth_cut_m) ++near[id];
      auto it = box.find(id);
      if (it == box.end())
        box[id] = cv::Rect(u, v, 1, 1);
      else
        it->second |= cv::Rect(u, v, 1, 1);
    }
  std::vector<Truth> out;
  for (const auto& [id, n] : pixels)
    if (n >= o.min_truth_pixels) out.push_back({id, box[id], near[id] >= o.min_truth_pixels});
  return out;
}

}  // namespace

std::optional<cv::Mat> LoadRenderMask(const io::RgbdSequence& seq, size_t i, cv::Size size) {
  char stamp[64];
  std::snprintf(stamp, sizeof stamp, "%.6f", seq.frames[i].t_rgb);
  const std::string path = JoinPath(seq.dir, std::string("mask/").append(stamp).append(".png"));
  if (!FileExists(path)) return std::nullopt;
  cv::Mat mask = cv::imread(path, cv::IMREAD_UNCHANGED);
  HSM_CHECK(!mask.empty() && mask.type() == CV_8UC1 && mask.size() == size, DataError, path,
            ": a mask must be an 8-bit single-channel PNG of the frame's size");
  return mask;
}

RgbdExtractResult ExtractRgbd(const io::RgbdSequence& seq, const RgbdExtractOptions& o) {
  o.Check();
  RgbdExtractResult r;
  const perception::HogExtractor hog(o.model ? o.model->hog : o.hog);
  perception::HumanTracker tracker(o.tracking);
  std::set<int> tracks;
  bool any_truth = false;
  DetectionScore score;
  r.scan = io::ForEachRgbdFrame(seq, o.skip_bad, [&](size_t i, const io::RgbdImages& img) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<perception::HumanDetection> det =
        perception::DetectHumans(img.depth_m, img.rgb, seq.camera, o.detection);
    r.detect_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double t = seq.frames[i].t_rgb;
    const std::vector<perception::TrackedHuman> tr = tracker.Update(t, det);
    const std::optional<std::vector<Truth>> truth = TruthOf(seq, i, img.depth_m, o);
    // Greedy one-to-one matching by IoU.
    std::vector<int> match(det.size(), -1);
    std::vector<double> iou_of(det.size(), 0);
    if (truth) {
      any_truth = true;
      struct P {
        double iou;
        size_t d, g;
      };
      std::vector<P> pairs;
      for (size_t d = 0; d < det.size(); ++d)
        for (size_t g = 0; g < truth->size(); ++g) {
          const double iou = perception::BoxIou(det[d].box, (*truth)[g].box);
          if (iou >= o.iou_threshold) pairs.push_back({iou, d, g});
        }
      std::sort(pairs.begin(), pairs.end(), [](const P& a, const P& b) {
        return a.iou != b.iou ? a.iou > b.iou : (a.d != b.d ? a.d < b.d : a.g < b.g);
      });
      std::vector<char> g_used(truth->size(), 0);
      for (const P& p : pairs) {
        if (match[p.d] >= 0 || g_used[p.g]) continue;
        match[p.d] = static_cast<int>(p.g);
        iou_of[p.d] = p.iou;
        g_used[p.g] = 1;
      }
      ++score.frames;
      score.detections += static_cast<long long>(det.size());
      for (size_t g = 0; g < truth->size(); ++g) {
        ++score.truth;
        if ((*truth)[g].in_range) ++score.truth_in_range;
        if (g_used[g]) {
          ++score.matched;
          if ((*truth)[g].in_range) ++score.matched_in_range;
        }
      }
    }
    Json people = Json::array();
    const auto t1 = std::chrono::steady_clock::now();
    for (size_t d = 0; d < det.size(); ++d) {
      RgbdDetectionFeatures f;
      f.t = t;
      f.track = tr[d].track;
      f.head_height_m = det[d].head_height_m;
      f.speed_m_s = tr[d].speed_m_s;
      if (truth && match[d] >= 0) f.truth = (*truth)[match[d]].id;
      hog.Compute(img.depth_m, img.rgb, det[d], &f.hog);
      if (o.model) {
        f.p.resize(o.model->labels.size());
        o.model->Probabilities(f.hog, f.p);
      }
      r.features.push_back(std::move(f));
    }
    r.hog_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    for (size_t d = 0; d < det.size(); ++d) {
      const auto& x = det[d];
      tracks.insert(tr[d].track);
      Json p = {{"track", tr[d].track},
                {"box", {x.box.x, x.box.y, x.box.width, x.box.height}},
                {"points", x.points},
                {"head", {x.head.x(), x.head.y(), x.head.z()}},
                {"head_height_m", x.head_height_m},
                {"floor", {x.floor_xy.x(), x.floor_xy.y()}},
                {"speed_m_s", tr[d].speed_m_s}};
      if (x.skin_ratio >= 0) p["skin_ratio"] = x.skin_ratio;
      const RgbdDetectionFeatures& f = r.features[r.features.size() - det.size() + d];
      if (!f.p.empty()) {
        p["p"] = f.p;
        p["context"] = o.model->labels.name(Argmax(f.p));
      }
      if (truth) {
        p["truth"] = match[d] >= 0 ? Json((*truth)[match[d]].id) : Json(nullptr);
        p["iou"] = iou_of[d];
      }
      people.push_back(p);
    }
    r.frames.push_back(
        {{"t", t}, {"frame", i}, {"people", people}, {"mean_speed_m_s", tracker.MeanSpeed()}});
  });
  if (any_truth) r.score = score;
  r.tracks = static_cast<int>(tracks.size());
  return r;
}

}  // namespace hsm::eval
