#include "hsm/perception/planes.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "hsm/core/error.h"
#include "hsm/core/plugin.h"

namespace hsm::perception {
namespace {

double Deg(double d) { return d * std::numbers::pi / 180; }

// The centroid, footprint area and principal extents of p's inliers.
void Describe(const io::PointCloud& in, double focal_px, Plane* plane) {
  Plane& p = *plane;
  const Eigen::Vector3d n = p.normal;
  p.area_m2 = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i : p.inliers) {
    const Eigen::Vector3d x = in.Point(i);
    sum += x;
    const double cos_inc = std::max(0.1, std::abs(n.dot(x.normalized())));
    p.area_m2 += (x.z() / focal_px) * (x.z() / focal_px) / cos_inc;
  }
  p.centroid = sum / static_cast<double>(p.inliers.size());
  // Principal extents within the plane.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : p.inliers) {
    const Eigen::Vector3d x = in.Point(i) - p.centroid;
    cov += x * x.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d a = es.eigenvectors().col(2), b = es.eigenvectors().col(1);
  double lo_a = std::numeric_limits<double>::infinity(), hi_a = -lo_a, lo_b = lo_a, hi_b = -lo_a;
  for (int i : p.inliers) {
    const Eigen::Vector3d x = in.Point(i) - p.centroid;
    lo_a = std::min(lo_a, x.dot(a)), hi_a = std::max(hi_a, x.dot(a));
    lo_b = std::min(lo_b, x.dot(b)), hi_b = std::max(hi_b, x.dot(b));
  }
  p.extent_m = Eigen::Vector2d(hi_a - lo_a, hi_b - lo_b);
}

// Desks and tables under clutter (§2.3.2's large structures): a working desk shows little of its
// top between keyboards, papers and binders, too little and too broken for a plane of its own,
// but the desk and the flat things on it face up at one height. The points that face up (normal
// within horizontal_tol_deg) at table heights, and belong to no floor or table plane yet, are
// binned in cells of 5 x 5 cm across and 4 cm in height; cells of two points or more that touch
// (26-neighbours) are one surface, a table when the cells it covers across reach
// min_table_area_m2 (its area). Its plane is horizontal (normal up) at the median height of its
// points.
void AddClutteredSurfaces(const io::PointCloud& in, const PlaneOptions& o, double focal_px,
                          double floor_height, PlaneSegmentation* out) {
  std::vector<char> taken(in.size(), 0);
  for (const Plane& p : out->planes)
    if (p.kind == PlaneKind::kFloor || p.kind == PlaneKind::kTable)
      for (int i : p.inliers) taken[static_cast<size_t>(i)] = 1;
  const Eigen::Vector3d up = out->up;
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - up.x() * up;
  if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitZ() - up.z() * up;
  e1.normalize();
  const Eigen::Vector3d e2 = up.cross(e1);
  const std::vector<Eigen::Vector3f> normal = SurfaceNormals(in, up, focal_px);
  const float cos_h = static_cast<float>(std::cos(Deg(o.horizontal_tol_deg)));
  constexpr double kCell = 0.05, kLayer = 0.04;
  using Key = std::array<int, 3>;
  std::map<Key, std::vector<int>> cells;
  for (size_t i = 0; i < in.size(); ++i) {
    if (taken[i] || normal[i].dot(up.cast<float>()) < cos_h) continue;
    const Eigen::Vector3d x = in.Point(i);
    const double height = x.dot(up) - floor_height;
    if (height < o.table_min_height_m || height > o.table_max_height_m) continue;
    const Key key{static_cast<int>(std::floor(x.dot(e1) / kCell)),
                  static_cast<int>(std::floor(x.dot(e2) / kCell)),
                  static_cast<int>(std::floor(height / kLayer))};
    cells[key].push_back(static_cast<int>(i));
  }
  std::map<Key, int> component;
  for (const auto& [key, points] : cells) {
    if (points.size() < 2 || component.count(key)) continue;
    Plane p;
    std::vector<Key> queue{key};
    std::set<std::pair<int, int>> footprint;
    component[key] = 1;
    for (size_t q = 0; q < queue.size(); ++q) {
      const Key at = queue[q];
      const std::vector<int>& here = cells[at];
      footprint.insert({at[0], at[1]});
      p.inliers.insert(p.inliers.end(), here.begin(), here.end());
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
          for (int c = -1; c <= 1; ++c) {
            const Key next{at[0] + a, at[1] + b, at[2] + c};
            const auto it = cells.find(next);
            if (it == cells.end() || it->second.size() < 2 || component.count(next)) continue;
            component[next] = 1;
            queue.push_back(next);
          }
    }
    std::vector<double> heights;
    heights.reserve(p.inliers.size());
    for (int i : p.inliers) heights.push_back(in.Point(static_cast<size_t>(i)).dot(up));
    std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
    p.normal = up;
    p.offset = -heights[heights.size() / 2];
    Describe(in, focal_px, &p);
    // Its area: the cells it covers across, the clutter's too (its points show a fraction).
    p.area_m2 = static_cast<double>(footprint.size()) * kCell * kCell;
    if (p.area_m2 < o.min_table_area_m2) continue;
    std::sort(p.inliers.begin(), p.inliers.end());
    p.kind = PlaneKind::kTable;
    p.cluttered = true;
    p.height_m = -p.offset - floor_height;
    out->planes.push_back(std::move(p));
  }
  std::stable_sort(out->planes.begin(), out->planes.end(), [](const Plane& a, const Plane& b) {
    return a.inliers.size() > b.inliers.size();
  });
}

}  // namespace

std::vector<Eigen::Vector3f> SurfaceNormals(const io::PointCloud& in, const Eigen::Vector3d& up,
                                            double focal_px, const std::vector<int>* only) {
  std::vector<Eigen::Vector3f> n(in.size(), Eigen::Vector3f::Zero());
  const int w = in.width, h = in.height;
  const auto at = [&](size_t i) {
    if (!in.Valid(i)) return;
    const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
    const double z = in.Point(i).z();
    const int k = std::max(2, static_cast<int>(std::lround(3 * z)));
    if (u < k || v < k || u + k >= w || v + k >= h) return;
    const size_t l = i - k, r = i + k, t = i - static_cast<size_t>(k) * w,
                 b = i + static_cast<size_t>(k) * w;
    if (!in.Valid(l) || !in.Valid(r) || !in.Valid(t) || !in.Valid(b)) return;
    const Eigen::Vector3d dx = in.Point(r) - in.Point(l), dy = in.Point(b) - in.Point(t);
    const double smooth = 2 * k * z / focal_px / std::sin(Deg(10));
    if (dx.norm() > smooth || dy.norm() > smooth) return;
    Eigen::Vector3d m = dx.cross(dy);
    if (m.norm() == 0) return;
    m.normalize();
    n[i] = (m.dot(up) < 0 ? -m : m).cast<float>();
  };
  if (only) {
    for (int i : *only) at(static_cast<size_t>(i));
  } else {
    for (size_t i = 0; i < in.size(); ++i) at(i);
  }
  return n;
}

std::string_view PlaneKindName(PlaneKind k) {
  switch (k) {
    case PlaneKind::kFloor:
      return "floor";
    case PlaneKind::kWall:
      return "wall";
    case PlaneKind::kTable:
      return "table";
    case PlaneKind::kOther:
      return "other";
  }
  return "?";
}

void PlaneOptions::Check() const {
  HSM_CHECK(min_inliers > 0, ConfigError, "planes.min_inliers must be > 0, got ", min_inliers);
  auto positive = [](double v, const char* name) {
    HSM_CHECK(std::isfinite(v) && v > 0, ConfigError, "planes.", name, " must be > 0, got ", v);
  };
  positive(angular_threshold_deg, "angular_threshold_deg");
  positive(distance_threshold_m, "distance_threshold_m");
  positive(max_depth_change_m, "max_depth_change_m");
  positive(normal_smoothing_px, "normal_smoothing_px");
  positive(max_curvature, "max_curvature");
  positive(max_up_tilt_deg, "max_up_tilt_deg");
  positive(horizontal_tol_deg, "horizontal_tol_deg");
  positive(vertical_tol_deg, "vertical_tol_deg");
  positive(min_floor_drop_m, "min_floor_drop_m");
  positive(min_table_area_m2, "min_table_area_m2");
  positive(min_wall_area_m2, "min_wall_area_m2");
  HSM_CHECK(std::isfinite(table_min_height_m) && std::isfinite(table_max_height_m) &&
                table_min_height_m < table_max_height_m,
            ConfigError, "planes.table_min_height_m must be below planes.table_max_height_m, got ",
            table_min_height_m, " and ", table_max_height_m);
}

Json PlaneOptions::ToJson() const {
  return {{"min_inliers", min_inliers},
          {"angular_threshold_deg", angular_threshold_deg},
          {"distance_threshold_m", distance_threshold_m},
          {"max_depth_change_m", max_depth_change_m},
          {"normal_smoothing_px", normal_smoothing_px},
          {"max_curvature", max_curvature},
          {"max_up_tilt_deg", max_up_tilt_deg},
          {"horizontal_tol_deg", horizontal_tol_deg},
          {"vertical_tol_deg", vertical_tol_deg},
          {"min_floor_drop_m", min_floor_drop_m},
          {"table_min_height_m", table_min_height_m},
          {"table_max_height_m", table_max_height_m},
          {"min_table_area_m2", min_table_area_m2},
          {"min_wall_area_m2", min_wall_area_m2}};
}

void ReadPlaneOptions(const Config& c, PlaneOptions* o) {
  c.Get("min_inliers", &o->min_inliers);
  c.Get("angular_threshold_deg", &o->angular_threshold_deg);
  c.Get("distance_threshold_m", &o->distance_threshold_m);
  c.Get("max_depth_change_m", &o->max_depth_change_m);
  c.Get("normal_smoothing_px", &o->normal_smoothing_px);
  c.Get("max_curvature", &o->max_curvature);
  c.Get("max_up_tilt_deg", &o->max_up_tilt_deg);
  c.Get("horizontal_tol_deg", &o->horizontal_tol_deg);
  c.Get("vertical_tol_deg", &o->vertical_tol_deg);
  c.Get("min_floor_drop_m", &o->min_floor_drop_m);
  c.Get("table_min_height_m", &o->table_min_height_m);
  c.Get("table_max_height_m", &o->table_max_height_m);
  c.Get("min_table_area_m2", &o->min_table_area_m2);
  c.Get("min_wall_area_m2", &o->min_wall_area_m2);
  o->Check();
}

PlaneSegmentation SegmentPlanes(const io::PointCloud& in, const PlaneOptions& o, double focal_px) {
  o.Check();
  HSM_CHECK(in.organised(), DataError, "plane segmentation needs an organised cloud (got ",
            in.width, " x ", in.height, ")");
  // PCL's integral-image normals read a window of normal_smoothing_px around each pixel and
  // crash on a smaller image.
  const int min_side = 2 * static_cast<int>(std::ceil(o.normal_smoothing_px)) + 2;
  HSM_CHECK(in.width >= min_side && in.height >= min_side, DataError,
            "plane segmentation: the cloud is ", in.width, " x ", in.height,
            " points, smaller than the normal window needs (", min_side, " x ", min_side,
            " for planes.normal_smoothing_px ", o.normal_smoothing_px, ")");
  HSM_CHECK(std::isfinite(focal_px) && focal_px > 0, DataError,
            "plane segmentation: the focal length must be > 0 pixels, got ", focal_px);
  size_t valid = 0;
  for (size_t i = 0; i < in.size(); ++i) valid += in.Valid(i);
  HSM_CHECK(valid > 0, DataError, "plane segmentation: the cloud has no valid point");
  // PCL's organised multi-plane segmentation, in libhsm_pcl.so (plugin/pcl_plugin.cc).
  using Segment = int (*)(const float*, int, int, const double*, int*, double*, int, char*, size_t);
  static const Segment segment = [] {
    const PluginLibrary lib =
        OpenPlugin(kPclPlugin, kPclPluginVersion, kPclPluginInterface, "Planes of point clouds");
    return PluginFunction<Segment>(lib, "hsm_pcl_planes");
  }();
  const double params[6] = {static_cast<double>(o.min_inliers),
                            Deg(o.angular_threshold_deg),
                            o.distance_threshold_m,
                            o.max_depth_change_m,
                            o.normal_smoothing_px,
                            o.max_curvature};
  std::vector<int> labels(in.size());
  const int capacity = static_cast<int>(in.size() / static_cast<size_t>(o.min_inliers)) + 1;
  std::vector<double> coeffs(4 * static_cast<size_t>(capacity));
  char err[512] = {};
  const int regions = segment(in.xyz.data(), in.width, in.height, params, labels.data(),
                              coeffs.data(), capacity, err, sizeof err);
  HSM_CHECK(regions >= 0, DataError, "plane segmentation (PCL): ", err);

  PlaneSegmentation out;
  std::vector<std::vector<int>> members(static_cast<size_t>(regions));
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i] >= 0) members[static_cast<size_t>(labels[i])].push_back(static_cast<int>(i));
  for (int r = 0; r < regions; ++r) {
    Plane p;
    p.inliers = std::move(members[static_cast<size_t>(r)]);
    Eigen::Vector3d n(coeffs[4 * r], coeffs[4 * r + 1], coeffs[4 * r + 2]);
    double d = coeffs[4 * r + 3];
    const double norm = n.norm();
    if (norm == 0 || p.inliers.empty()) continue;
    n /= norm, d /= norm;
    if (d < 0) n = -n, d = -d;  // the camera (origin) on the normal's side: n . 0 + d > 0
    p.normal = n;
    p.offset = d;
    Describe(in, focal_px, &p);
    out.planes.push_back(std::move(p));
  }
  // Regions of one plane that an object cuts apart (a tabletop around the things on it) are one
  // plane: normals within the angular threshold, offsets within the distance threshold at the
  // regions' range (PCL's depth-dependent rule, threshold x z^2).
  const double cos_merge = std::cos(Deg(o.angular_threshold_deg));
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t a = 0; a < out.planes.size() && !merged; ++a)
      for (size_t b = a + 1; b < out.planes.size() && !merged; ++b) {
        Plane& p = out.planes[a];
        const Plane& q = out.planes[b];
        const double z = std::max(p.centroid.z(), q.centroid.z());
        if (p.normal.dot(q.normal) < cos_merge ||
            std::abs(p.offset - q.offset) > o.distance_threshold_m * z * z)
          continue;
        const double np = static_cast<double>(p.inliers.size()),
                     nq = static_cast<double>(q.inliers.size());
        p.normal = (np * p.normal + nq * q.normal).normalized();
        p.offset = (np * p.offset + nq * q.offset) / (np + nq);
        p.inliers.insert(p.inliers.end(), q.inliers.begin(), q.inliers.end());
        Describe(in, focal_px, &p);
        out.planes.erase(out.planes.begin() + static_cast<long>(b));
        merged = true;
      }
  }
  std::sort(out.planes.begin(), out.planes.end(),
            [](const Plane& a, const Plane& b) { return a.inliers.size() > b.inliers.size(); });

  // Up: the largest plane whose normal, pointing to the camera, lies within max_up_tilt_deg of
  // the optical -y. Normals point to the camera's side, so a surface below the camera (floor,
  // table) points up, while a wall ahead of a camera looking down, or a ceiling, points down.
  const Eigen::Vector3d optical_up(0, -1, 0);
  for (const Plane& p : out.planes) {
    if (p.normal.dot(optical_up) >= std::cos(Deg(o.max_up_tilt_deg))) {
      out.up = p.normal;
      out.up_from_plane = true;
      break;
    }
  }
  // Heights along up (the camera at 0), horizontal and vertical planes.
  const double cos_h = std::cos(Deg(o.horizontal_tol_deg));
  const double sin_v = std::sin(Deg(o.vertical_tol_deg));
  int lowest = -1;
  for (size_t k = 0; k < out.planes.size(); ++k) {
    Plane& p = out.planes[k];
    p.height_m = p.centroid.dot(out.up);
    const bool horizontal = std::abs(p.normal.dot(out.up)) >= cos_h;
    if (horizontal && (lowest < 0 || p.height_m < out.planes[lowest].height_m))
      lowest = static_cast<int>(k);
  }
  // The floor: the lowest horizontal plane, when it lies at least min_floor_drop_m below the
  // camera (a tabletop seen from above, with the floor cropped away or out of view, lies
  // closer).
  double floor_height = 0;
  if (lowest >= 0 && out.planes[lowest].height_m <= -o.min_floor_drop_m) {
    out.floor = true;
    floor_height = out.planes[lowest].height_m;
    out.planes[lowest].kind = PlaneKind::kFloor;
  }
  for (Plane& p : out.planes) {
    if (p.kind == PlaneKind::kFloor) {
      p.height_m = 0;
      continue;
    }
    if (out.floor) p.height_m -= floor_height;
    const double along_up = std::abs(p.normal.dot(out.up));
    if (along_up >= cos_h) {
      if (out.floor && p.area_m2 >= o.min_table_area_m2 && p.height_m >= o.table_min_height_m &&
          p.height_m <= o.table_max_height_m)
        p.kind = PlaneKind::kTable;
    } else if (along_up <= sin_v && p.area_m2 >= o.min_wall_area_m2) {
      p.kind = PlaneKind::kWall;
    }
  }
  if (out.floor) AddClutteredSurfaces(in, o, focal_px, floor_height, &out);
  if (!out.floor) {
    // No floor in view: the largest horizontal plane below the camera supports the objects.
    for (Plane& p : out.planes)
      if (std::abs(p.normal.dot(out.up)) >= cos_h && p.height_m < 0 &&
          p.area_m2 >= o.min_table_area_m2) {
        p.kind = PlaneKind::kTable;
        break;
      }
  }
  // The table: the largest table surface by area (a desk before a box's top).
  for (size_t k = 0; k < out.planes.size(); ++k)
    if (out.planes[k].kind == PlaneKind::kTable &&
        (out.table < 0 || out.planes[k].area_m2 > out.planes[out.table].area_m2))
      out.table = static_cast<int>(k);
  return out;
}

}  // namespace hsm::perception
