#include "hsm/perception/depth_human_detection.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <tuple>
#include <utility>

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
  HSM_CHECK(neighbour_px >= 1 && neighbour_px <= 8, ConfigError,
            "detection.neighbour_px must be in 1..8, got ", neighbour_px);
  HSM_CHECK(min_body_points >= 1, ConfigError, "detection.min_body_points must be >= 1, got ",
            min_body_points);
  HSM_CHECK(std::isfinite(merge_radius_m) && merge_radius_m >= 0, ConfigError,
            "detection.merge_radius_m must be >= 0, got ", merge_radius_m);
  HSM_CHECK(std::isfinite(limb_radius_m) && limb_radius_m >= 0, ConfigError,
            "detection.limb_radius_m must be >= 0, got ", limb_radius_m);
  HSM_CHECK(std::isfinite(limb_max_share) && limb_max_share >= 0 && limb_max_share <= 1,
            ConfigError, "detection.limb_max_share must be in [0, 1], got ", limb_max_share);
  HSM_CHECK(std::isfinite(skin_ratio_min) && skin_ratio_min >= 0 && skin_ratio_min <= 1,
            ConfigError, "detection.skin_ratio_min must be in [0, 1], got ", skin_ratio_min);
  HSM_CHECK(decimate >= 1 && decimate <= 4, ConfigError, "detection.decimate must be in 1..4, got ",
            decimate);
  HSM_CHECK(pos(reference_range_m), ConfigError, "detection.reference_range_m must be > 0, got ",
            reference_range_m);
  HSM_CHECK(std::isfinite(max_above_head_m) && max_above_head_m >= 0, ConfigError,
            "detection.max_above_head_m must be >= 0 (0 = off), got ", max_above_head_m);
  HSM_CHECK(std::isfinite(max_head_width_m) && max_head_width_m >= 0, ConfigError,
            "detection.max_head_width_m must be >= 0 (0 = off), got ", max_head_width_m);
  HSM_CHECK(std::isfinite(min_body_width_m) && min_body_width_m >= 0, ConfigError,
            "detection.min_body_width_m must be >= 0 (0 = off), got ", min_body_width_m);
}

HumanDetectionOptions HumanDetectionOptions::Thesis() {
  HumanDetectionOptions o;
  o.depth_cut_m = 2.0;
  o.range_scaled = false;
  o.max_above_head_m = o.max_head_width_m = o.min_body_width_m = 0;
  o.exclude_flat = false;
  return o;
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
  c.Get("neighbour_px", &o->neighbour_px);
  c.Get("min_body_points", &o->min_body_points);
  c.Get("merge_radius_m", &o->merge_radius_m);
  c.Get("limb_radius_m", &o->limb_radius_m);
  c.Get("limb_max_share", &o->limb_max_share);
  c.Get("skin_ratio_min", &o->skin_ratio_min);
  c.Get("decimate", &o->decimate);
  c.Get("range_scaled", &o->range_scaled);
  c.Get("reference_range_m", &o->reference_range_m);
  c.Get("max_above_head_m", &o->max_above_head_m);
  c.Get("max_head_width_m", &o->max_head_width_m);
  c.Get("min_body_width_m", &o->min_body_width_m);
  c.Get("exclude_flat", &o->exclude_flat);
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

// What painting a body's mask needs: the frame, the back-projection terms and the samples.
struct PaintInput {
  const cv::Mat* depth_m;
  const float* col[3];
  const float* row[3];
  const HumanDetector::Point* pts;
  const uint16_t* owner;
  int pw, pad;
  float height, cut, floor_cut, gate2;
  float inv_ref;  // 1 / reference range when the gate widens with range, else 0
};

// The squared growth gate at range z: gate2 max(1, z / reference)^2.
inline float GateAt(float gate2, float inv_ref, float z) {
  const float r = z * inv_ref;
  return r > 1 ? gate2 * r * r : gate2;
}

// Paints the body `id`, whose samples lie in the grid box [gu0, gu1] x [gv0, gv1], into *mask:
// its samples, and every other pixel with depth above the floor cut whose point is within the
// gate of the body's sample at a corner of the pixel's grid cell (D x D pixels between four
// samples); where the cell's corners belong to several bodies, the pixel goes to the nearest
// sample's. Returns the pixels painted and their box.
template <int D>
int PaintBody(const PaintInput& in, int gu0, int gv0, int gu1, int gv1, uint16_t id, cv::Mat* mask,
              cv::Rect* box) {
  const int w = in.depth_m->cols, h = in.depth_m->rows, pw = in.pw;
  int u_lo = w, v_lo = h, u_hi = -1, v_hi = -1, points = 0;
  // Cell (gu, gv): pixels (gu - pad) D + [0, D) x (gv - pad) D + [0, D), corners (gu, gv) (its
  // first pixel), (gu + 1, gv), (gu, gv + 1), (gu + 1, gv + 1). Cells left of or above the
  // image's first samples lie outside it.
  for (int gv = std::max(gv0 - 1, in.pad); gv <= gv1; ++gv) {
    const int v0 = (gv - in.pad) * D, rows = std::min(D, h - v0);
    const float* depth[D];
    uint8_t* m[D];
    float rx[D], ry[D], rz[D];
    for (int dv = 0; dv < rows; ++dv) {
      depth[dv] = in.depth_m->ptr<float>(v0 + dv);
      m[dv] = mask->ptr<uint8_t>(v0 + dv);
      rx[dv] = in.row[0][v0 + dv], ry[dv] = in.row[1][v0 + dv], rz[dv] = in.row[2][v0 + dv];
    }
    int row_points[D] = {};
    const uint16_t* own = in.owner + gv * pw;
    for (int gu = std::max(gu0 - 1, in.pad); gu <= gu1; ++gu) {
      const int g = gv * pw + gu;
      const int corner[4] = {g, g + 1, g + pw, g + pw + 1};
      const uint16_t o[4] = {own[gu], own[gu + 1], own[gu + pw], own[gu + pw + 1]};
      if (o[0] != id && o[1] != id && o[2] != id && o[3] != id) continue;
      bool others = false;
      for (int c = 0; c < 4; ++c) others |= (o[c] != id) & (o[c] != 0);
      const int u0 = (gu - in.pad) * D;
      bool painted_col[D] = {};
      auto paint = [&](int dv, int du) {
        m[dv][u0 + du] = 255;
        ++row_points[dv];
        painted_col[du] = true;
      };
      // A pixel other than the sample.
      auto pixel = [&](int dv, int du) {
        const int u = u0 + du;
        const float z = depth[dv][u];
        if (!(z > 0 && z <= in.cut)) return;
        const float pz = z * (in.col[2][u] + rz[dv]) + in.height;
        if (pz < in.floor_cut) return;
        const float px = z * (in.col[0][u] + rx[dv]), py = z * (in.col[1][u] + ry[dv]);
        float best = GateAt(in.gate2, in.inv_ref, z);
        bool take = false;
        for (int c = 0; c < 4; ++c) {
          if (o[c] == 0 || (!others && o[c] != id)) continue;
          const HumanDetector::Point& q = in.pts[corner[c]];
          const float dx = px - q.x, dy = py - q.y, dz = pz - q.z;
          const float d2 = dx * dx + dy * dy + dz * dz;
          if (d2 > best) continue;
          take = o[c] == id;
          if (!others) break;  // any of its own corners will do
          best = d2;           // else the nearest corner's body
        }
        if (take) paint(dv, du);
      };
      if (o[0] == id) paint(0, 0);
      const int cols = std::min(D, w - u0);
      if (rows == D && cols == D) {
#pragma GCC unroll 16
        for (int dv = 0; dv < D; ++dv)
#pragma GCC unroll 16
          for (int du = 0; du < D; ++du)
            if (du != 0 || dv != 0) pixel(dv, du);
      } else {
        for (int dv = 0; dv < rows; ++dv)
          for (int du = 0; du < cols; ++du)
            if (du != 0 || dv != 0) pixel(dv, du);
      }
      for (int du = 0; du < D; ++du)
        if (painted_col[du]) u_lo = std::min(u_lo, u0 + du), u_hi = std::max(u_hi, u0 + du);
    }
    for (int dv = 0; dv < rows; ++dv)
      if (row_points[dv] > 0) {
        v_lo = std::min(v_lo, v0 + dv), v_hi = std::max(v_hi, v0 + dv);
        points += row_points[dv];
      }
  }
  *box = cv::Rect(u_lo, v_lo, u_hi - u_lo + 1, v_hi - v_lo + 1);
  return points;
}

// The widest part of a component's seed band (its points within epsilon of the seed height h)
// along the band's longer floor axis, parts split where consecutive points are more than `gap`
// apart: a head, or each of two raised hands, not the two hands together.
float WidestBandPart(const std::vector<int>& component,
                     const std::vector<HumanDetector::Point>& pts, double h, double epsilon,
                     double gap, std::vector<float>* proj) {
  float x0 = std::numeric_limits<float>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (int i : component)
    if (std::abs(pts[i].z - h) <= epsilon) {
      x0 = std::min(x0, pts[i].x), x1 = std::max(x1, pts[i].x);
      y0 = std::min(y0, pts[i].y), y1 = std::max(y1, pts[i].y);
    }
  if (!(x1 >= x0)) return 0;
  const bool along_x = x1 - x0 >= y1 - y0;
  proj->clear();
  for (int i : component)
    if (std::abs(pts[i].z - h) <= epsilon) proj->push_back(along_x ? pts[i].x : pts[i].y);
  std::sort(proj->begin(), proj->end());
  float widest = 0, start = (*proj)[0];
  for (size_t k = 1; k <= proj->size(); ++k)
    if (k == proj->size() || (*proj)[k] - (*proj)[k - 1] > gap) {
      widest = std::max(widest, (*proj)[k - 1] - start);
      if (k < proj->size()) start = (*proj)[k];
    }
  return widest;
}

// The horizontal unit axis perpendicular to the line of sight from the camera (the floor frame's
// origin) to `centroid` (the y axis for a centroid at the origin).
std::pair<float, float> AcrossSight(const Eigen::Vector2d& centroid) {
  const double n = centroid.norm();
  if (n == 0) return {0.0f, 1.0f};
  return {static_cast<float>(-centroid.y() / n), static_cast<float>(centroid.x() / n)};
}

// A component's extent across the line of sight: its floor points projected on AcrossSight.
float WidthAcrossSight(const std::vector<int>& component,
                       const std::vector<HumanDetector::Point>& pts,
                       const Eigen::Vector2d& centroid) {
  const auto [ax, ay] = AcrossSight(centroid);
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (int i : component) {
    const float s = ax * pts[i].x + ay * pts[i].y;
    lo = std::min(lo, s), hi = std::max(hi, s);
  }
  return hi >= lo ? hi - lo : 0.0f;
}

}  // namespace

HumanDetector::HumanDetector(const HumanDetectionOptions& o) { set_options(o); }

void HumanDetector::set_options(const HumanDetectionOptions& o) {
  o.Check();
  o_ = o;
}

std::vector<HumanDetection> HumanDetector::Detect(const cv::Mat& depth_m, const cv::Mat& bgr,
                                                  const io::CameraConfig& cam) {
  const HumanDetectionOptions& o = o_;
  HSM_CHECK(depth_m.type() == CV_32FC1, DataError, "DetectHumans: depth must be CV_32FC1 metres");
  HSM_CHECK(depth_m.cols == cam.width && depth_m.rows == cam.height, DataError,
            "DetectHumans: depth is ", depth_m.cols, "x", depth_m.rows, ", the camera ", cam.width,
            "x", cam.height);
  HSM_CHECK(bgr.empty() || (bgr.type() == CV_8UC3 && bgr.size() == depth_m.size()), DataError,
            "DetectHumans: the colour image must be CV_8UC3 of the depth's size");
  const int w = depth_m.cols, h = depth_m.rows, dec = o.decimate;
  // The sample grid: pixel (gu dec, gv dec) is sample (gu, gv) at index (gv + pad) pw + gu + pad.
  const int gw = (w + dec - 1) / dec, gh = (h + dec - 1) / dec;
  const int pad = (o.neighbour_px + dec - 1) / dec;  // the neighbourhood radius in samples
  if (gw + 2 * pad != grid_w_ || gh + 2 * pad != grid_h_ || pad != pad_) {
    grid_w_ = gw + 2 * pad, grid_h_ = gh + 2 * pad, pad_ = pad;
    const size_t n = static_cast<size_t>(grid_w_) * grid_h_;
    pts_.assign(n, {0, 0, 0});
    weight_.assign(n, 0);
    gate2_.assign(n, 0);
    free_.assign(n + 8, 0);  // + 8: whole-word reads at the last row
    slice_.assign(n, -1);
    owner_.assign(n, 0);
    offsets_.clear();
    for (int dv = -pad; dv <= pad; ++dv)
      for (int du = -pad; du <= pad; ++du)
        if (du != 0 || dv != 0) offsets_.push_back(dv * grid_w_ + du);
  }
  const int pw = grid_w_;
  std::fill(owner_.begin(), owner_.end(), 0);
  // Back-projection: point = r (z (u - cx) / fx, z (v - cy) / fy, z) + (0, 0, height), i.e. on
  // floor axis a z (col[a][u] + row[a][v]) (+ height on z).
  const Eigen::Matrix3d r = FloorFromCamera(cam);
  for (int a = 0; a < 3; ++a) {
    col_[a].resize(w), row_[a].resize(h);
    for (int u = 0; u < w; ++u) col_[a][u] = static_cast<float>(r(a, 0) * (u - cam.cx) / cam.fx);
    for (int v = 0; v < h; ++v)
      row_[a][v] = static_cast<float>(r(a, 1) * (v - cam.cy) / cam.fy + r(a, 2));
  }
  const float height = static_cast<float>(cam.height_m);
  const float cut = static_cast<float>(o.depth_cut_m);
  const float floor_cut = static_cast<float>(o.floor_cut_m);
  const int slices =
      static_cast<int>(std::floor((o.scan_top_m - o.scan_bottom_m) / o.slice_m + 1e-9)) + 1;
  const double top = o.scan_top_m, inv_slice = 1.0 / o.slice_m;
  count_.assign(slices, 0.0f);
  const int per_sample = dec * dec;  // the full-resolution pixels a sample stands for
  const float gate2 = static_cast<float>(o.neighbour_m * o.neighbour_m);
  const float inv_ref = o.range_scaled ? static_cast<float>(1.0 / o.reference_range_m) : 0.0f;
  // Seed bins, slice_m high, from the lowest slice's h - epsilon up to the top's h + epsilon.
  const double bin_lo = top - (slices - 1) * o.slice_m - o.epsilon_m;
  const int nbins = static_cast<int>(std::floor((top + o.epsilon_m - bin_lo) * inv_slice)) + 1;
  bins_.resize(nbins);
  for (auto& b : bins_) b.clear();
  // 1-2: background cut and points in the floor frame, at the samples.
  for (int gv = 0; gv < gh; ++gv) {
    const int v = gv * dec;
    const float* row = depth_m.ptr<float>(v);
    const float rx = row_[0][v], ry = row_[1][v], rz = row_[2][v];
    const int g0 = (gv + pad) * pw + pad;
    for (int gu = 0; gu < gw; ++gu) {
      const int u = gu * dec, g = g0 + gu;
      const float z = row[u];
      free_[g] = 0;
      if (!(z > 0 && z <= cut)) continue;
      const float pz = z * (col_[2][u] + rz) + height;
      if (pz < floor_cut) continue;
      free_[g] = 1;
      pts_[g] = {z * (col_[0][u] + rx), z * (col_[1][u] + ry), pz};
      const float zr = z * inv_ref;  // range in reference ranges (0: not scaled)
      weight_[g] = o.range_scaled ? per_sample * zr * zr : static_cast<float>(per_sample);
      gate2_[g] = GateAt(gate2, inv_ref, z);
      // Slice k covers heights (top - (k + 1/2) slice, top - (k - 1/2) slice].
      const double t = (top - pz) * inv_slice + 0.5;  // k = floor(t)
      const int k = t >= 0 && t < slices ? static_cast<int>(t) : -1;
      slice_[g] = k;
      if (k >= 0) count_[k] += weight_[g];
      const double b = (pz - bin_lo) * inv_slice;
      if (b >= 0 && b < nbins) bins_[static_cast<int>(b)].push_back(g);
    }
  }
  // Horizontal surfaces (hsm, exclude_flat): a sample whose point kFlatRows pixel rows
  // below lies farther along the floor than twice it drops (and on the same surface, within two
  // gates) is on a table top or a seat, not on a standing body, whose surfaces face the camera;
  // the growth does not enter it, so a desk in front of a person stays out of the body. Eight
  // rows, so that depth noise between neighbouring rows does not make a body look flat.
  constexpr int kFlatRows = 8;
  const int flat_step = std::max(1, kFlatRows / dec);
  if (o.exclude_flat) {
    for (int gv = 0; gv + flat_step < gh; ++gv) {
      const int g0 = (gv + pad) * pw + pad;
      for (int gu = 0; gu < gw; ++gu) {
        const int g = g0 + gu, n = g + flat_step * pw;
        if (!free_[g] || !free_[n] || pts_[g].z > cam.height_m) continue;
        const float dx = pts_[n].x - pts_[g].x, dy = pts_[n].y - pts_[g].y;
        const float dz = pts_[n].z - pts_[g].z;
        const float run2 = dx * dx + dy * dy;
        if (run2 > 4 * dz * dz && run2 <= 4 * gate2_[g]) {
          free_[g] = 0;
          if (slice_[g] >= 0) count_[slice_[g]] -= weight_[g];
        }
      }
    }
  }
  auto take = [&](int g) {
    free_[g] = 0;
    if (slice_[g] >= 0) count_[slice_[g]] -= weight_[g];
  };
  // A box of samples (inclusive grid coordinates) in pixels: with the pixels up to dec - 1 on
  // either side that the samples' grid cells may give the body (PaintBody).
  auto pixels = [&](int gu0, int gv0, int gu1, int gv1) {
    const int u0 = std::max(0, (gu0 - pad) * dec - (dec - 1));
    const int v0 = std::max(0, (gv0 - pad) * dec - (dec - 1));
    return cv::Rect(u0, v0, std::min(w, (gu1 - pad + 1) * dec) - u0,
                    std::min(h, (gv1 - pad + 1) * dec) - v0);
  };
  // A neighbourhood row fits an 8-byte word of free_ up to radius 3.
  const bool word_rows = 2 * pad + 1 <= 8;
  const uint64_t row_mask =
      word_rows && 2 * pad + 1 < 8 ? (uint64_t{1} << (8 * (2 * pad + 1))) - 1 : ~uint64_t{0};
  int row_start[7] = {};  // offsets of the neighbourhood rows' first samples
  for (int r = 0; word_rows && r <= 2 * pad; ++r) row_start[r] = (r - pad) * pw - pad;
  // A slice's weight may drift below a whole count by float rounding as samples are taken.
  const float min_slice_weight = static_cast<float>(o.min_slice_points) - 1e-3f;
  std::vector<HumanDetection> out;
  bodies_.clear();
  cv::Mat ycrcb;
  // 3: the scan, top down.
  for (int k = 0; k < slices; ++k) {
    if (count_[k] < min_slice_weight) continue;
    const double hk = top - k * o.slice_m;
    seeds_.clear();
    const int b0 = static_cast<int>(std::floor((hk - o.epsilon_m - bin_lo) * inv_slice)) - 1;
    const int b1 = static_cast<int>(std::floor((hk + o.epsilon_m - bin_lo) * inv_slice)) + 1;
    for (int b = std::max(0, b0); b <= std::min(nbins - 1, b1); ++b)
      for (int g : bins_[b])
        if (free_[g] && std::abs(pts_[g].z - hk) <= o.epsilon_m) seeds_.push_back(g);
    std::sort(seeds_.begin(), seeds_.end());  // raster order
    for (int s : seeds_) {
      if (!free_[s]) continue;
      // Connected component from this seed (all seeds it reaches join it).
      queue_.assign(1, s);
      take(s);
      for (size_t q = 0; q < queue_.size(); ++q) {
        const int i = queue_[q];
        const Point pi = pts_[i];
        const float gi = gate2_[i];
        auto visit = [&](int j) {
          const float dx = pts_[j].x - pi.x, dy = pts_[j].y - pi.y, dz = pts_[j].z - pi.z;
          if (dx * dx + dy * dy + dz * dz > gi) return;
          take(j);
          queue_.push_back(j);
        };
        if (word_rows) {
          // The neighbourhood's rows as 8-byte words of free_ (one byte per sample, 0 or 1; the
          // centre is taken already): inside a body they are all zero.
          uint64_t words[7], any = 0;
          for (int r = 0; r <= 2 * pad; ++r) {
            std::memcpy(&words[r], free_.data() + i + row_start[r], sizeof(uint64_t));
            any |= words[r];
          }
          if ((any & row_mask) == 0) continue;
          for (int r = 0; r <= 2 * pad; ++r)
            for (uint64_t word = words[r] & row_mask; word != 0; word &= word - 1)
              visit(i + row_start[r] + std::countr_zero(word) / 8);
        } else {
          for (const int off : offsets_)
            if (free_[i + off]) visit(i + off);
        }
      }
      const int nq = static_cast<int>(queue_.size());
      Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
      Body part{nq, 0.0, pw, grid_h_, -1, -1};
      float top_z = -std::numeric_limits<float>::infinity();
      for (int i : queue_) {
        centroid += Eigen::Vector2d(pts_[i].x, pts_[i].y);
        part.weight += weight_[i];
        top_z = std::max(top_z, pts_[i].z);
        const int gu = i % pw, gv = i / pw;
        part.gu0 = std::min(part.gu0, gu), part.gv0 = std::min(part.gv0, gv);
        part.gu1 = std::max(part.gu1, gu), part.gv1 = std::max(part.gv1, gv);
      }
      centroid /= static_cast<double>(nq);
      const cv::Rect part_box = pixels(part.gu0, part.gv0, part.gu1, part.gv1);
      // A part of a body already found (same spot on the floor, or a limb beside it whose box
      // touches the body's) joins it.
      const cv::Rect near_part(part_box.x - 2, part_box.y - 2, part_box.width + 4,
                               part_box.height + 4);
      int into = -1;
      for (size_t e = 0; e < out.size(); ++e) {
        const Body& body = bodies_[e];
        const double d = (out[e].floor_xy - centroid).norm();
        const bool limb = part.weight < o.limb_max_share * body.weight && d < o.limb_radius_m &&
                          (pixels(body.gu0, body.gv0, body.gu1, body.gv1) & near_part).area() > 0;
        if (d < o.merge_radius_m || limb) into = static_cast<int>(e);
      }
      if (into >= 0) {
        Body& body = bodies_[into];
        const double n0 = body.samples, n1 = nq;
        out[into].floor_xy = (n0 * out[into].floor_xy + n1 * centroid) / (n0 + n1);
        body.samples += nq;
        body.weight += part.weight;
        body.gu0 = std::min(body.gu0, part.gu0), body.gv0 = std::min(body.gv0, part.gv0);
        body.gu1 = std::max(body.gu1, part.gu1), body.gv1 = std::max(body.gv1, part.gv1);
        for (int i : queue_) owner_[i] = static_cast<uint16_t>(into + 1);
        continue;
      }
      if (part.weight < o.min_body_points) continue;  // rejected, stays used
      // Shape: nothing far above the seed slice, and a head-sized seed band.
      if (o.max_above_head_m > 0 && top_z > hk + o.max_above_head_m) continue;
      if (o.max_head_width_m > 0 &&
          WidestBandPart(queue_, pts_, hk, o.epsilon_m, o.neighbour_m, &band_) > o.max_head_width_m)
        continue;
      if (o.min_body_width_m > 0 && WidthAcrossSight(queue_, pts_, centroid) < o.min_body_width_m)
        continue;
      HumanDetection d;
      if (!bgr.empty()) {
        // The share of skin among the body's pixels in the upper fifth of its box (the head),
        // reported with every colour image, a reason to reject with skin_ratio_min > 0.
        const int rows = std::max(1, part_box.height / 5);
        cv::cvtColor(bgr(cv::Rect(part_box.x, part_box.y, part_box.width, rows)), ycrcb,
                     cv::COLOR_BGR2YCrCb);
        int skin = 0, all = 0;
        for (int i : queue_) {
          const int u = (i % pw - pad) * dec - part_box.x, v = (i / pw - pad) * dec - part_box.y;
          if (v >= rows) continue;
          ++all;
          skin += Skin(ycrcb.at<cv::Vec3b>(v, u));
        }
        d.skin_ratio = all > 0 ? static_cast<double>(skin) / all : 0.0;
        if (d.skin_ratio < o.skin_ratio_min) continue;
      }
      if (out.size() >= std::numeric_limits<uint16_t>::max()) continue;  // owner_'s range
      int head_n = 0;
      Eigen::Vector3d head = Eigen::Vector3d::Zero();
      for (int i : queue_) {
        if (std::abs(pts_[i].z - hk) <= o.epsilon_m) {
          head += Eigen::Vector3d(pts_[i].x, pts_[i].y, pts_[i].z);
          ++head_n;
        }
        owner_[i] = static_cast<uint16_t>(out.size() + 1);
      }
      d.floor_xy = centroid;
      d.head = head_n > 0 ? Eigen::Vector3d(head / head_n) : Eigen::Vector3d(0, 0, hk);
      d.head_height_m = hk;
      out.push_back(std::move(d));
      bodies_.push_back(part);
    }
  }
  // The masks at full resolution: each body's samples and the pixels of their grid cells near
  // them (PaintBody).
  PaintInput in{&depth_m,
                {col_[0].data(), col_[1].data(), col_[2].data()},
                {row_[0].data(), row_[1].data(), row_[2].data()},
                pts_.data(),
                owner_.data(),
                pw,
                pad,
                height,
                cut,
                floor_cut,
                gate2,
                inv_ref};
  BodyShapes(&out);
  for (size_t e = 0; e < out.size(); ++e) {
    HumanDetection& d = out[e];
    const Body& b = bodies_[e];
    const uint16_t id = static_cast<uint16_t>(e + 1);
    d.mask.create(h, w, CV_8UC1);  // continuous
    std::memset(d.mask.data, 0, d.mask.total());
    switch (dec) {
      case 1:
        d.points = PaintBody<1>(in, b.gu0, b.gv0, b.gu1, b.gv1, id, &d.mask, &d.box);
        break;
      case 2:
        d.points = PaintBody<2>(in, b.gu0, b.gv0, b.gu1, b.gv1, id, &d.mask, &d.box);
        break;
      case 3:
        d.points = PaintBody<3>(in, b.gu0, b.gv0, b.gu1, b.gv1, id, &d.mask, &d.box);
        break;
      default:
        d.points = PaintBody<4>(in, b.gu0, b.gv0, b.gu1, b.gv1, id, &d.mask, &d.box);
    }
  }
  return out;
}

void HumanDetector::BodyShapes(std::vector<HumanDetection>* out) const {
  if (out->empty()) return;
  // Per body: the unit vector across its line of sight, and the running extremes.
  struct Shape {
    float ax = 0, ay = 1, lo = std::numeric_limits<float>::infinity(), hi = -lo, reach2 = 0;
  };
  std::vector<Shape> shapes(out->size());
  for (size_t e = 0; e < out->size(); ++e)
    std::tie(shapes[e].ax, shapes[e].ay) = AcrossSight((*out)[e].floor_xy);
  for (size_t i = 0; i < owner_.size(); ++i) {
    if (owner_[i] == 0) continue;
    const size_t e = owner_[i] - 1;
    Shape& s = shapes[e];
    const Point& p = pts_[i];
    const float proj = s.ax * p.x + s.ay * p.y;
    s.lo = std::min(s.lo, proj), s.hi = std::max(s.hi, proj);
    const float dx = p.x - static_cast<float>((*out)[e].floor_xy.x());
    const float dy = p.y - static_cast<float>((*out)[e].floor_xy.y());
    s.reach2 = std::max(s.reach2, dx * dx + dy * dy);
  }
  for (size_t e = 0; e < out->size(); ++e) {
    HumanDetection& d = (*out)[e];
    const Shape& s = shapes[e];
    d.reach_m = std::sqrt(s.reach2);
    d.width_m = s.hi >= s.lo ? s.hi - s.lo : 0.0;
  }
}

std::vector<HumanDetection> DetectHumans(const cv::Mat& depth_m, const cv::Mat& bgr,
                                         const io::CameraConfig& cam,
                                         const HumanDetectionOptions& o) {
  thread_local HumanDetector detector;
  detector.set_options(o);
  return detector.Detect(depth_m, bgr, cam);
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

void ReadTrackerOptions(const Config& c, TrackerOptions* o) {
  c.Get("max_speed_m_s", &o->max_speed_m_s);
  c.Get("gate_floor_m", &o->gate_floor_m);
  c.Get("max_gap_s", &o->max_gap_s);
  c.Get("speed_window_s", &o->speed_window_s);
  o->Check();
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
