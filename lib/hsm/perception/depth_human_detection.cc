#include "hsm/perception/depth_human_detection.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "hsm/core/error.h"

namespace hsm::perception {

void HumanDetectionOptions::Check() const {
  auto pos = [](double v) { return std::isfinite(v) && v > 0; };
  HSM_CHECK(pos(depth_cut_m), ConfigError, "detection.depth_cut_m must be > 0, got ", depth_cut_m);
  HSM_CHECK(std::isfinite(floor_cut_m) && floor_cut_m >= 0, ConfigError,
            "detection.floor_cut_m must be >= 0, got ", floor_cut_m);
  HSM_CHECK(pos(scan_top_m) && pos(scan_bottom_m) && scan_top_m > scan_bottom_m, ConfigError,
            "detection.scan_top_m must be above detection.scan_bottom_m (> 0), got ", scan_top_m,
            " and ", scan_bottom_m);
  HSM_CHECK(pos(slice_m) && slice_m <= scan_top_m - scan_bottom_m, ConfigError,
            "detection.slice_m must be in (0, scan_top_m - scan_bottom_m], got ", slice_m);
  HSM_CHECK(min_slice_points >= 1, ConfigError, "detection.min_slice_points must be >= 1, got ",
            min_slice_points);
  HSM_CHECK(pos(epsilon_m), ConfigError, "detection.epsilon_m must be > 0, got ", epsilon_m);
  HSM_CHECK(pos(neighbour_m), ConfigError, "detection.neighbour_m must be > 0, got ", neighbour_m);
  HSM_CHECK(min_body_points >= 1, ConfigError, "detection.min_body_points must be >= 1, got ",
            min_body_points);
  HSM_CHECK(std::isfinite(skin_ratio_min) && skin_ratio_min >= 0 && skin_ratio_min <= 1,
            ConfigError, "detection.skin_ratio_min must be in [0, 1], got ", skin_ratio_min);
}

void ReadHumanDetectionOptions(const Config& c, HumanDetectionOptions* o) {
  c.Get("depth_cut_m", &o->depth_cut_m);
  c.Get("floor_cut_m", &o->floor_cut_m);
  c.Get("scan_top_m", &o->scan_top_m);
  c.Get("scan_bottom_m", &o->scan_bottom_m);
  c.Get("slice_m", &o->slice_m);
  c.Get("min_slice_points", &o->min_slice_points);
  c.Get("epsilon_m", &o->epsilon_m);
  c.Get("neighbour_m", &o->neighbour_m);
  c.Get("min_body_points", &o->min_body_points);
  c.Get("skin_ratio_min", &o->skin_ratio_min);
  o->Check();
}

namespace {

// floor_from_camera of a camera at height h with the config's pitch (down) and roll.
Eigen::Matrix3d FloorFromCamera(const io::CameraConfig& cam) {
  Eigen::Matrix3d base;
  base.col(0) = Eigen::Vector3d(0, -1, 0);  // camera x (right) -> floor -y
  base.col(1) = Eigen::Vector3d(0, 0, -1);  // camera y (down) -> floor -z
  base.col(2) = Eigen::Vector3d(1, 0, 0);   // camera z (forward) -> floor x
  const double pitch = cam.pitch_deg * M_PI / 180.0, roll = cam.roll_deg * M_PI / 180.0;
  return base * Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitX()).toRotationMatrix() *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Skin in YCrCb (Chai and Ngan's box): Cr in [133, 173], Cb in [77, 127].
bool Skin(const cv::Vec3b& ycrcb) {
  return ycrcb[1] >= 133 && ycrcb[1] <= 173 && ycrcb[2] >= 77 && ycrcb[2] <= 127;
}

}  // namespace

std::vector<HumanDetection> DetectHumans(const cv::Mat& depth_m, const cv::Mat& bgr,
                                         const io::CameraConfig& cam,
                                         const HumanDetectionOptions& o) {
  o.Check();
  HSM_CHECK(depth_m.type() == CV_32FC1, DataError, "DetectHumans: depth must be CV_32FC1 metres");
  HSM_CHECK(depth_m.cols == cam.width && depth_m.rows == cam.height, DataError,
            "DetectHumans: depth is ", depth_m.cols, "x", depth_m.rows, ", the camera ", cam.width,
            "x", cam.height);
  HSM_CHECK(bgr.empty() || (bgr.type() == CV_8UC3 && bgr.size() == depth_m.size()), DataError,
            "DetectHumans: the colour image must be CV_8UC3 of the depth's size");
  const int w = depth_m.cols, h = depth_m.rows, n = w * h;
  const Eigen::Matrix3d r = FloorFromCamera(cam);
  // 1-2: background cut and points in the floor frame.
  std::vector<Eigen::Vector3f> pts(n);
  std::vector<char> valid(n, 0), used(n, 0);
  const int slices =
      static_cast<int>(std::floor((o.scan_top_m - o.scan_bottom_m) / o.slice_m + 1e-9)) + 1;
  std::vector<int> slice_of(n, -1), count(slices, 0);
  for (int v = 0; v < h; ++v) {
    const float* row = depth_m.ptr<float>(v);
    for (int u = 0; u < w; ++u) {
      const double z = row[u];
      if (!(z > 0 && z <= o.depth_cut_m)) continue;
      const Eigen::Vector3d pc((u - cam.cx) * z / cam.fx, (v - cam.cy) * z / cam.fy, z);
      const Eigen::Vector3d pf = r * pc + Eigen::Vector3d(0, 0, cam.height_m);
      if (pf.z() < o.floor_cut_m) continue;
      const int i = v * w + u;
      valid[i] = 1;
      pts[i] = pf.cast<float>();
      // Slice k covers heights (top - (k + 1/2) slice, top - (k - 1/2) slice].
      const int k = static_cast<int>(std::floor((o.scan_top_m - pf.z()) / o.slice_m + 0.5));
      if (k >= 0 && k < slices) {
        slice_of[i] = k;
        ++count[k];
      }
    }
  }
  cv::Mat ycrcb;
  if (!bgr.empty() && o.skin_ratio_min > 0) cv::cvtColor(bgr, ycrcb, cv::COLOR_BGR2YCrCb);
  auto take = [&](int i) {
    used[i] = 1;
    if (slice_of[i] >= 0) --count[slice_of[i]];
  };
  const float gate2 = static_cast<float>(o.neighbour_m * o.neighbour_m);
  std::vector<HumanDetection> out;
  std::vector<int> queue, seeds;
  // 3: the scan, top down.
  for (int k = 0; k < slices; ++k) {
    if (count[k] < o.min_slice_points) continue;
    const double hk = o.scan_top_m - k * o.slice_m;
    seeds.clear();
    for (int i = 0; i < n; ++i)
      if (valid[i] && !used[i] && std::abs(pts[i].z() - hk) <= o.epsilon_m) seeds.push_back(i);
    for (int s : seeds) {
      if (used[s]) continue;
      // Connected component from this seed (all seeds it reaches join it).
      queue.assign(1, s);
      take(s);
      for (size_t q = 0; q < queue.size(); ++q) {
        const int i = queue[q], u = i % w, v = i / w;
        for (int dv = -1; dv <= 1; ++dv)
          for (int du = -1; du <= 1; ++du) {
            const int uu = u + du, vv = v + dv;
            if ((du == 0 && dv == 0) || uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
            const int j = vv * w + uu;
            if (!valid[j] || used[j] || (pts[j] - pts[i]).squaredNorm() > gate2) continue;
            take(j);
            queue.push_back(j);
          }
      }
      if (static_cast<int>(queue.size()) < o.min_body_points) continue;  // rejected, stays used
      HumanDetection d;
      d.points = static_cast<int>(queue.size());
      d.mask = cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
      int u0 = w, v0 = h, u1 = -1, v1 = -1, head_n = 0;
      Eigen::Vector3d head = Eigen::Vector3d::Zero();
      Eigen::Vector2d xy = Eigen::Vector2d::Zero();
      for (int i : queue) {
        const int u = i % w, v = i / w;
        d.mask.at<uint8_t>(v, u) = 255;
        u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
        xy += pts[i].head<2>().cast<double>();
        if (std::abs(pts[i].z() - hk) <= o.epsilon_m) {
          head += pts[i].cast<double>();
          ++head_n;
        }
      }
      d.box = cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
      d.floor_xy = xy / d.points;
      d.head = head_n > 0 ? Eigen::Vector3d(head / head_n) : Eigen::Vector3d(0, 0, hk);
      d.head_height_m = hk;
      if (!ycrcb.empty()) {
        // The share of skin among the body's pixels in the upper fifth of its box (the head).
        const int top = v0 + std::max(1, (v1 - v0 + 1) / 5);
        int skin = 0, all = 0;
        for (int i : queue) {
          if (i / w >= top) continue;
          ++all;
          skin += Skin(ycrcb.at<cv::Vec3b>(i / w, i % w));
        }
        d.skin_ratio = all > 0 ? static_cast<double>(skin) / all : 0.0;
        if (d.skin_ratio < o.skin_ratio_min) continue;
      }
      out.push_back(std::move(d));
    }
  }
  return out;
}

void TrackerOptions::Check() const {
  HSM_CHECK(std::isfinite(max_speed_m_s) && max_speed_m_s > 0, ConfigError,
            "tracking.max_speed_m_s must be > 0, got ", max_speed_m_s);
  HSM_CHECK(std::isfinite(gate_floor_m) && gate_floor_m > 0, ConfigError,
            "tracking.gate_floor_m must be > 0, got ", gate_floor_m);
  HSM_CHECK(std::isfinite(max_gap_s) && max_gap_s > 0, ConfigError,
            "tracking.max_gap_s must be > 0, got ", max_gap_s);
  HSM_CHECK(std::isfinite(speed_window_s) && speed_window_s > 0, ConfigError,
            "tracking.speed_window_s must be > 0, got ", speed_window_s);
}

HumanTracker::HumanTracker(const TrackerOptions& o) : o_(o) { o_.Check(); }

std::vector<TrackedHuman> HumanTracker::Update(double t,
                                               const std::vector<HumanDetection>& detections) {
  HSM_CHECK(std::isfinite(t) && t > last_t_, DataError, "HumanTracker: time ", t,
            " does not follow ", last_t_);
  last_t_ = t;
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& k) { return t - k.t > o_.max_gap_s; }),
                tracks_.end());
  // Greedy by distance over all (detection, track) pairs inside their gates.
  struct Pair {
    double d;
    size_t det, trk;
  };
  std::vector<Pair> pairs;
  for (size_t i = 0; i < detections.size(); ++i)
    for (size_t k = 0; k < tracks_.size(); ++k) {
      const double d = (detections[i].floor_xy - tracks_[k].xy).norm();
      const double gate = std::max(o_.gate_floor_m, o_.max_speed_m_s * (t - tracks_[k].t));
      if (d <= gate) pairs.push_back({d, i, k});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.d != b.d ? a.d < b.d : (a.det != b.det ? a.det < b.det : a.trk < b.trk);
  });
  std::vector<int> det_track(detections.size(), -1);
  std::vector<char> trk_used(tracks_.size(), 0);
  std::vector<TrackedHuman> out(detections.size());
  for (const Pair& p : pairs) {
    if (det_track[p.det] >= 0 || trk_used[p.trk]) continue;
    det_track[p.det] = static_cast<int>(p.trk);
    trk_used[p.trk] = 1;
  }
  double sum = 0;
  for (size_t i = 0; i < detections.size(); ++i) {
    if (det_track[i] >= 0) {
      Track& k = tracks_[det_track[i]];
      const double dt = t - k.t;
      const double v = (detections[i].floor_xy - k.xy).norm() / dt;
      const double a = 1 - std::exp(-dt / o_.speed_window_s);  // E[|v|], exponential window
      k.speed = k.has_speed ? k.speed + a * (v - k.speed) : v;
      k.has_speed = true;
      k.xy = detections[i].floor_xy;
      k.t = t;
      out[i] = {k.id, k.speed};
    } else {
      tracks_.push_back({next_id_++, detections[i].floor_xy, t, 0.0, false});
      out[i] = {tracks_.back().id, 0.0};
    }
    sum += out[i].speed_m_s;
  }
  mean_speed_ = detections.empty() ? 0.0 : sum / detections.size();
  return out;
}

double BoxIou(const cv::Rect& a, const cv::Rect& b) {
  if (a.area() <= 0 || b.area() <= 0) return 0;
  const double inter = (a & b).area();
  return inter / (a.area() + b.area() - inter);
}

}  // namespace hsm::perception
