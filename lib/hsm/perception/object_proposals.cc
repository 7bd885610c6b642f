#include "hsm/perception/object_proposals.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>
#include <unordered_map>

#include "hsm/core/error.h"
#include "hsm/core/plugin.h"

namespace hsm::perception {

void ObjectProposalOptions::Check() const {
  HSM_CHECK(std::isfinite(min_height_m) && min_height_m > 0, ConfigError,
            "objects.min_height_m must be > 0, got ", min_height_m);
  HSM_CHECK(std::isfinite(max_height_m) && max_height_m > min_height_m, ConfigError,
            "objects.max_height_m must be above objects.min_height_m, got ", max_height_m);
  HSM_CHECK(std::isfinite(gap_m) && gap_m > 0, ConfigError, "objects.gap_m must be > 0, got ",
            gap_m);
  HSM_CHECK(min_points > 0, ConfigError, "objects.min_points must be > 0, got ", min_points);
  HSM_CHECK(merge_top_m >= 0, ConfigError, "objects.merge_top_m must be >= 0, got ", merge_top_m);
  HSM_CHECK(std::isfinite(merge_growth) && merge_growth >= 0, ConfigError,
            "objects.merge_growth must be >= 0, got ", merge_growth);
  HSM_CHECK(min_part_fraction >= 0 && min_part_fraction < 1, ConfigError,
            "objects.min_part_fraction must be in [0, 1), got ", min_part_fraction);
  HSM_CHECK(std::isfinite(concavity_deg) && concavity_deg > 0, ConfigError,
            "objects.concavity_deg must be > 0, got ", concavity_deg);
  HSM_CHECK(std::isfinite(voxel_m) && voxel_m > 0 && std::isfinite(seed_m) && seed_m > voxel_m,
            ConfigError, "objects.voxel_m must be > 0 and objects.seed_m above it");
}

Json ObjectProposalOptions::ToJson() const {
  return {{"min_height_m", min_height_m},
          {"max_height_m", max_height_m},
          {"gap_m", gap_m},
          {"min_points", min_points},
          {"merge_growth", merge_growth},
          {"merge_top_m", merge_top_m},
          {"merge_occluded", merge_occluded},
          {"split_stacked", split_stacked},
          {"split_concave", split_concave},
          {"concavity_deg", concavity_deg},
          {"min_part_fraction", min_part_fraction},
          {"voxel_m", voxel_m},
          {"seed_m", seed_m}};
}

void ReadObjectProposalOptions(const Config& c, ObjectProposalOptions* o) {
  c.Get("min_height_m", &o->min_height_m);
  c.Get("max_height_m", &o->max_height_m);
  c.Get("gap_m", &o->gap_m);
  c.Get("min_points", &o->min_points);
  c.Get("merge_growth", &o->merge_growth);
  c.Get("merge_top_m", &o->merge_top_m);
  c.Get("merge_occluded", &o->merge_occluded);
  c.Get("split_stacked", &o->split_stacked);
  c.Get("split_concave", &o->split_concave);
  c.Get("concavity_deg", &o->concavity_deg);
  c.Get("min_part_fraction", &o->min_part_fraction);
  c.Get("voxel_m", &o->voxel_m);
  c.Get("seed_m", &o->seed_m);
  o->Check();
}

namespace {

// Breadth-first over the 8-neighbours on the pixel grid from the pixels in `queue`: take(from, to)
// claims pixel `to` for the search (true) or leaves it (false).
template <typename Take>
void GrowOnPixelGrid(const io::PointCloud& c, std::vector<int> queue, Take take) {
  for (size_t q = 0; q < queue.size(); ++q) {
    const int i = queue[q], u = i % c.width, v = i / c.width;
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du) {
        const int uu = u + du, vv = v + dv;
        if ((du == 0 && dv == 0) || uu < 0 || vv < 0 || uu >= c.width || vv >= c.height) continue;
        const int j = vv * c.width + uu;
        if (take(i, j)) queue.push_back(j);
      }
  }
}

// LCCP (libhsm_pcl.so) on one piece: its parts, each a list of point indices.
std::vector<std::vector<int>> SplitConcave(const io::PointCloud& c, const std::vector<int>& points,
                                           const ObjectProposalOptions& o) {
  using Lccp = int (*)(const float*, int, const double*, int*, char*, size_t);
  static const Lccp lccp = [] {
    const PluginLibrary lib =
        OpenPlugin(kPclPlugin, kPclPluginVersion, kPclPluginInterface, "Concave-edge splits");
    return PluginFunction<Lccp>(lib, "hsm_pcl_lccp");
  }();
  std::vector<float> xyz;
  xyz.reserve(3 * points.size());
  for (int i : points)
    xyz.insert(xyz.end(), &c.xyz[3 * static_cast<size_t>(i)],
               &c.xyz[3 * static_cast<size_t>(i)] + 3);
  // PCL's example: spatial importance 1, normal importance 4, smoothness 0.1, no minimum size.
  const double params[7] = {o.voxel_m, o.seed_m, 1.0, 4.0, o.concavity_deg, 0.1, 0};
  std::vector<int> label(points.size(), 0);
  char err[512] = {};
  const int segments =
      lccp(xyz.data(), static_cast<int>(points.size()), params, label.data(), err, sizeof err);
  HSM_CHECK(segments >= 0, DataError, "concave-edge split (PCL LCCP): ", err);
  // A split stands when two parts or more each hold min_part_fraction of the piece (and
  // min_points): small parts are shards of one curved object (a bowl's inside), not objects;
  // their points, and those no supervoxel took, join the neighbouring large part.
  std::map<int, size_t> size;
  for (int l : label) ++size[l];
  const size_t big = std::max<size_t>(static_cast<size_t>(o.min_points),
                                      static_cast<size_t>(o.min_part_fraction * points.size()));
  int large = 0;
  for (const auto& [l, k] : size) large += l != 0 && k >= big;
  if (large < 2) return {points};
  for (int& l : label) {
    if (l != 0 && size[l] < big) l = 0;
  }
  // Breadth-first from the labelled points over pixel neighbours within the piece, so every
  // point gets the label of the nearest large part (the piece is connected).
  std::unordered_map<int, size_t> at;
  for (size_t k = 0; k < points.size(); ++k) at[points[k]] = k;
  std::vector<int> seeds;
  for (size_t k = 0; k < points.size(); ++k) {
    if (label[k] != 0) seeds.push_back(points[k]);
  }
  GrowOnPixelGrid(c, std::move(seeds), [&](int from, int to) {
    const auto it = at.find(to);
    if (it == at.end() || label[it->second] != 0) return false;
    label[it->second] = label[at.at(from)];
    return true;
  });
  std::map<int, std::vector<int>> parts;
  for (size_t k = 0; k < points.size(); ++k) {
    if (label[k] != 0) parts[label[k]].push_back(points[k]);
  }
  std::vector<std::vector<int>> out;
  for (auto& [l, p] : parts) out.push_back(std::move(p));
  return out;
}

// The longest side of the smallest rectangle around points' feet on the plane (axes e1, e2).
double FootprintLength(const io::PointCloud& c, const Eigen::Vector3d& e1,
                       const Eigen::Vector3d& e2, const std::vector<int>& points) {
  std::vector<cv::Point2f> f;
  f.reserve(points.size());
  for (int i : points) {
    const Eigen::Vector3d x = c.Point(static_cast<size_t>(i));
    f.emplace_back(static_cast<float>(x.dot(e1)), static_cast<float>(x.dot(e2)));
  }
  if (f.size() < 3) return 0;
  const cv::RotatedRect r = cv::minAreaRect(f);
  return std::max(r.size.width, r.size.height);
}

// Each piece's highest point above the plane and its mean depth's square (at least 1): the depth
// noise, and so every height tolerance, grows with the square of range.
struct PieceTops {
  std::vector<double> top, z2;
};
PieceTops Tops(const io::PointCloud& c, const Plane& plane,
               const std::vector<std::vector<int>>& pieces) {
  PieceTops t{std::vector<double>(pieces.size(), 0), std::vector<double>(pieces.size(), 1)};
  for (size_t i = 0; i < pieces.size(); ++i) {
    double z = 0;
    for (int k : pieces[i]) {
      const Eigen::Vector3d x = c.Point(static_cast<size_t>(k));
      t.top[i] = std::max(t.top[i], plane.normal.dot(x) + plane.offset);
      z += x.z();
    }
    z /= static_cast<double>(std::max<size_t>(1, pieces[i].size()));
    t.z2[i] = std::max(1.0, z * z);
  }
  return t;
}

// Union-find over piece indices; Join keeps the lower index.
struct PieceSets {
  std::vector<int> root;
  explicit PieceSets(size_t n) : root(n) {
    for (size_t i = 0; i < n; ++i) root[i] = static_cast<int>(i);
  }
  int Find(int x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  }
};

// Moves piece `gone` into piece `keep` (gone is left empty).
void Absorb(int keep, int gone, std::vector<std::vector<int>>* pieces) {
  auto& k = (*pieces)[keep];
  auto& g = (*pieces)[gone];
  k.insert(k.end(), g.begin(), g.end());
  g.clear();
}

void DropEmpty(std::vector<std::vector<int>>* pieces) {
  pieces->erase(std::remove_if(pieces->begin(), pieces->end(),
                               [](const std::vector<int>& p) { return p.empty(); }),
                pieces->end());
}

// Pieces that touch on the pixel grid become one when together they reach at most
// (1 + growth) times as far across the plane as the larger alone and their tops lie within
// top_m max(1, z^2) of each other: the parts of one object seen apart (a mug's near wall and
// the inside of its far wall, which share the rim), not two objects side by side.
void MergeCompact(const io::PointCloud& c, const Plane& plane, const Eigen::Vector3d& e1,
                  const Eigen::Vector3d& e2, const std::vector<int>& piece, double growth,
                  double top_m, std::vector<std::vector<int>>* pieces) {
  const int w = c.width, h = c.height;
  std::set<std::pair<int, int>> touch;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int a = piece[static_cast<size_t>(v) * w + u];
      if (a < 0) continue;
      for (const auto& [du, dv] :
           {std::pair{1, 0}, std::pair{0, 1}, std::pair{1, 1}, std::pair{-1, 1}}) {
        const int uu = u + du, vv = v + dv;
        if (uu < 0 || uu >= w || vv >= h) continue;
        const int b = piece[static_cast<size_t>(vv) * w + uu];
        if (b >= 0 && b != a) touch.insert({std::min(a, b), std::max(a, b)});
      }
    }
  PieceSets sets(pieces->size());
  PieceTops t = Tops(c, plane, *pieces);
  std::vector<double> length(pieces->size());
  for (size_t i = 0; i < pieces->size(); ++i) length[i] = FootprintLength(c, e1, e2, (*pieces)[i]);
  for (bool merged = true; merged;) {
    merged = false;
    for (const auto& [pa, pb] : touch) {
      const int a = sets.Find(pa), b = sets.Find(pb);
      if (a == b || std::abs(t.top[a] - t.top[b]) > top_m * std::max(t.z2[a], t.z2[b])) continue;
      std::vector<int> both = (*pieces)[a];
      both.insert(both.end(), (*pieces)[b].begin(), (*pieces)[b].end());
      const double l = FootprintLength(c, e1, e2, both);
      if (l > (1 + growth) * std::max(length[a], length[b])) continue;
      const int keep = std::min(a, b), gone = std::max(a, b);
      Absorb(keep, gone, pieces);
      length[keep] = l;
      t.top[keep] = std::max(t.top[a], t.top[b]);
      t.z2[keep] = std::max(t.z2[a], t.z2[b]);
      sets.root[gone] = keep;
      merged = true;
    }
  }
  DropEmpty(pieces);
}

// Pieces that something nearer cuts apart become one: an object behind an occluder shows on
// both sides of it. Each image row and column is followed both ways; two pieces are bridged on
// that line when between a pixel of one and the next pixel of the other there are only pixels
// without data, points off the plane in no piece (a depth edge's flying pixels) and points off
// the plane nearer than both by more than the connection gap (the occluder: at least one), never
// the plane. They merge when they are bridged on at least half the rows, or half the columns,
// that cross the smaller of the two, and their tops lie within merge_top_m max(1, z^2) of each
// other.
void MergeOccluded(const io::PointCloud& c, const Plane& plane, const ObjectProposalOptions& o,
                   double focal_px, std::vector<std::vector<int>>* pieces) {
  const int w = c.width, h = c.height;
  std::vector<int> label(c.size(), -1);
  // The lines (rows, columns) that cross each piece, and those on which two pieces are bridged.
  std::vector<std::set<int>> rows(pieces->size()), cols(pieces->size());
  for (size_t p = 0; p < pieces->size(); ++p)
    for (int i : (*pieces)[p]) {
      label[i] = static_cast<int>(p);
      rows[p].insert(i / w);
      cols[p].insert(i % w);
    }
  std::map<std::pair<int, int>, std::pair<std::set<int>, std::set<int>>> bridged;
  const auto gap = [&](double z) {
    return std::max(o.gap_m * std::max(1.0, z * z), 4 * z / focal_px);
  };
  // Per pixel: depth (NaN without data) and whether the point lies off the plane.
  std::vector<float> depth(c.size(), std::numeric_limits<float>::quiet_NaN());
  std::vector<char> raised(c.size(), 0);
  for (size_t i = 0; i < c.size(); ++i) {
    if (!c.Valid(i)) continue;
    const Eigen::Vector3d x = c.Point(i);
    depth[i] = static_cast<float>(x.z());
    raised[i] = plane.normal.dot(x) + plane.offset >= o.min_height_m * std::max(1.0, x.z() * x.z());
  }
  // Follows one line from pixel `start` in steps of `step` (negative: backwards).
  const auto scan = [&](int start, int step, int count, bool row, int line) {
    int last = -1;  // the last pixel of a piece at the depth being followed
    double last_z = 0, last_gap = 0, deepest_between = 0;
    bool occluded = false, blocked = false;
    for (int k = 0; k < count; ++k) {
      const int i = start + k * step;
      const double z = depth[i];
      if (std::isnan(z)) continue;
      if (last < 0) {
        if (label[i] >= 0) last = i, last_z = z, last_gap = gap(z);
        continue;
      }
      if (raised[i] && z < last_z - last_gap) {  // an occluder
        occluded = true;
        deepest_between = std::max(deepest_between, z);
        continue;
      }
      if (label[i] < 0) {
        blocked |= !raised[i];  // the plane
        continue;               // points off the plane in no piece: a depth edge's flying pixels
      }
      if (label[i] != label[last] && occluded && !blocked && deepest_between < z - gap(z)) {
        auto& lines = bridged[{std::min(label[i], label[last]), std::max(label[i], label[last])}];
        (row ? lines.first : lines.second).insert(line);
      }
      last = i, last_z = z, last_gap = gap(z);
      occluded = blocked = false;
      deepest_between = 0;
    }
  };
  for (int v = 0; v < h; ++v) {
    scan(v * w, 1, w, true, v);
    scan(v * w + w - 1, -1, w, true, v);
  }
  for (int u = 0; u < w; ++u) {
    scan(u, w, h, false, u);
    scan((h - 1) * w + u, -w, h, false, u);
  }
  const PieceTops t = Tops(c, plane, *pieces);
  PieceSets sets(pieces->size());
  for (const auto& [ab, lines] : bridged) {
    const auto [a, b] = ab;
    const bool across_rows = 2 * lines.first.size() >= std::min(rows[a].size(), rows[b].size());
    const bool across_cols = 2 * lines.second.size() >= std::min(cols[a].size(), cols[b].size());
    if ((!across_rows && !across_cols) ||
        std::abs(t.top[a] - t.top[b]) > o.merge_top_m * std::max(t.z2[a], t.z2[b]))
      continue;
    const int ra = sets.Find(a), rb = sets.Find(b);
    if (ra == rb) continue;
    Absorb(std::min(ra, rb), std::max(ra, rb), pieces);
    sets.root[std::max(ra, rb)] = std::min(ra, rb);
  }
  DropEmpty(pieces);
}

// Objects stacked on others (a box on a box, or lying across one). A level top of a piece: its
// up-facing points (normal within 15 degrees of the plane's) at one height, within
// merge_top_m / 2 max(1, z^2), at least min_points / 3 of them. The points higher than that top by
// merge_top_m max(1, z^2) whose feet lie inside its footprint (the convex hull of its points'
// feet, shrunk by 1.5 cm) stand on it; with min_points of them, and with the feet of the top
// and of what stands on it covering 60 % of that hull (in 2 cm cells: a surface, not a star's
// arms), they and the points above the top's height joined to them on the pixel grid are the
// upper object, the rest the lower one.
// The lowest top that splits a piece is taken, and each part is looked at again. A bowl's inner
// floor has only its own walls above it, and their feet lie outside the floor.
void SplitStacked(const io::PointCloud& c, const Plane& plane, const Eigen::Vector3d& e1,
                  const Eigen::Vector3d& e2, const ObjectProposalOptions& o, double focal_px,
                  std::vector<std::vector<int>>* pieces) {
  // A piece is cut at most this many times over (a stack of up to 2^3 objects).
  constexpr int kMaxCuts = 3;
  std::vector<int> large;  // the points of pieces that could hold two objects
  for (const auto& p : *pieces)
    if (static_cast<int>(p.size()) >= 2 * o.min_points)
      large.insert(large.end(), p.begin(), p.end());
  const std::vector<Eigen::Vector3f> normal = SurfaceNormals(c, plane.normal, focal_px, &large);
  const float cos_up = static_cast<float>(std::cos(15 * M_PI / 180));
  const Eigen::Vector3f up = plane.normal.cast<float>();
  // Per point of those pieces: its height above the plane, the step merge_top_m max(1, z^2) and
  // its foot on the plane.
  std::vector<double> height(c.size(), 0), step(c.size(), 0);
  std::vector<cv::Point2f> foot(c.size());
  for (int i : large) {
    const Eigen::Vector3d x = c.Point(static_cast<size_t>(i));
    height[i] = plane.normal.dot(x) + plane.offset;
    step[i] = o.merge_top_m * std::max(1.0, x.z() * x.z());
    foot[i] = cv::Point2f(static_cast<float>(x.dot(e1)), static_cast<float>(x.dot(e2)));
  }
  std::vector<char> in(c.size(), 0), upper(c.size(), 0);  // cleared after every use
  // One cut of `points` into the rest and what stands on a level top, or nothing.
  const auto split = [&](const std::vector<int>& points) -> std::vector<std::vector<int>> {
    if (static_cast<int>(points.size()) < 2 * o.min_points) return {};
    std::vector<int> up_facing;
    std::set<int> bins;  // of 1 cm of height, lowest first
    for (int i : points) {
      if (normal[i].dot(up) < cos_up) continue;
      up_facing.push_back(i);
      bins.insert(static_cast<int>(std::floor(height[i] / 0.01)));
    }
    for (int bin : bins) {
      const double h = (bin + 0.5) * 0.01;
      std::vector<cv::Point2f> top;
      for (int i : up_facing)
        if (std::abs(height[i] - h) <= 0.5 * step[i]) top.push_back(foot[i]);
      if (3 * static_cast<int>(top.size()) < o.min_points) continue;
      std::vector<cv::Point2f> hull;
      cv::convexHull(top, hull);
      std::vector<int> standing;
      for (int i : points)
        if (height[i] > h + step[i] && cv::pointPolygonTest(hull, foot[i], true) >= 0.015)
          standing.push_back(i);
      if (static_cast<int>(standing.size()) < o.min_points) continue;
      // The top must be a surface, not the arms of a star (a chair's base around its column):
      // its feet and those of what stands on it (which hides the top beneath) cover most of the
      // hull, in 2 cm cells.
      std::set<std::pair<int, int>> covered;
      const auto cover = [&](const cv::Point2f& f) {
        covered.insert(
            {static_cast<int>(std::floor(f.x / 0.02)), static_cast<int>(std::floor(f.y / 0.02))});
      };
      for (const auto& f : top) cover(f);
      for (int i : standing) cover(foot[i]);
      if (static_cast<double>(covered.size()) * 0.02 * 0.02 < 0.6 * cv::contourArea(hull)) continue;
      // What stands on the top, grown over the piece's pixels above the top's height.
      for (int i : points) in[i] = 1;
      for (int i : standing) upper[i] = 1;
      GrowOnPixelGrid(c, standing, [&](int, int j) {
        if (!in[j] || upper[j] || height[j] <= h + 0.5 * step[j]) return false;
        upper[j] = 1;
        return true;
      });
      std::vector<int> above, rest;
      for (int i : points) (upper[i] ? above : rest).push_back(i);
      for (int i : points) in[i] = upper[i] = 0;
      if (static_cast<int>(rest.size()) < o.min_points) continue;
      return {std::move(rest), std::move(above)};
    }
    return {};
  };
  // Each piece, and each part of a cut, is looked at again (with the number of cuts behind it).
  std::vector<std::vector<int>> out;
  std::vector<std::pair<std::vector<int>, int>> pending;
  for (auto& p : *pieces) pending.emplace_back(std::move(p), 0);
  while (!pending.empty()) {
    auto [points, cuts] = std::move(pending.back());
    pending.pop_back();
    std::vector<std::vector<int>> parts;
    if (cuts < kMaxCuts) parts = split(points);
    if (parts.empty()) {
      out.push_back(std::move(points));
    } else {
      for (auto& part : parts) pending.emplace_back(std::move(part), cuts + 1);
    }
  }
  *pieces = std::move(out);
}

}  // namespace

std::vector<ObjectProposal> ProposeObjects(const io::PointCloud& c, const PlaneSegmentation& s,
                                           int support, const ObjectProposalOptions& o,
                                           double focal_px) {
  o.Check();
  HSM_CHECK(c.organised(), DataError, "object proposals need an organised cloud");
  HSM_CHECK(std::isfinite(focal_px) && focal_px > 0, DataError,
            "object proposals: the focal length must be > 0 pixels, got ", focal_px);
  HSM_CHECK(support >= 0 && support < static_cast<int>(s.planes.size()), DataError,
            "object proposals: no support plane ", support, " (", s.planes.size(), " planes)");
  const Plane& plane = s.planes[support];
  const Eigen::Vector3d n = plane.normal;
  // Axes in the plane: e1 along the camera's x projected onto it, e2 = n x e1.
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - n.x() * n;
  if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitZ() - n.z() * n;
  e1.normalize();
  const Eigen::Vector3d e2 = n.cross(e1);
  std::vector<cv::Point2f> foot;
  foot.reserve(plane.inliers.size());
  for (int i : plane.inliers) {
    const Eigen::Vector3d x = c.Point(i);
    foot.emplace_back(static_cast<float>(x.dot(e1)), static_cast<float>(x.dot(e2)));
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(foot, hull);

  const int w = c.width, h = c.height;
  std::vector<char> own(c.size(), 0), cand(c.size(), 0);
  for (int i : plane.inliers) own[i] = 1;
  for (size_t i = 0; i < c.size(); ++i) {
    if (own[i] || !c.Valid(i)) continue;
    const Eigen::Vector3d x = c.Point(i);
    const double above = n.dot(x) + plane.offset;  // the normal points to the camera's side
    const double z2 = std::max(1.0, x.z() * x.z());
    if (above < o.min_height_m * z2 || above > o.max_height_m) continue;
    const cv::Point2f f(static_cast<float>(x.dot(e1)), static_cast<float>(x.dot(e2)));
    if (cv::pointPolygonTest(hull, f, false) < 0) continue;
    cand[i] = 1;
  }
  // Connected pieces (8-neighbours closer than the gap), by flood fill.
  std::vector<int> piece(c.size(), -1), stack;
  std::vector<std::vector<int>> pieces;
  for (size_t start = 0; start < c.size(); ++start) {
    if (!cand[start] || piece[start] >= 0) continue;
    std::vector<int> points;
    const int id = static_cast<int>(pieces.size());
    stack.assign(1, static_cast<int>(start));
    piece[start] = id;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      points.push_back(i);
      const Eigen::Vector3d x = c.Point(i);
      const double gap = std::max(o.gap_m * std::max(1.0, x.z() * x.z()), 4 * x.z() / focal_px);
      const int u = i % w, v = i / w;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if ((du == 0 && dv == 0) || uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
          const int j = vv * w + uu;
          if (!cand[j] || piece[j] >= 0 || (c.Point(j) - x).norm() > gap) continue;
          piece[j] = id;
          stack.push_back(j);
        }
    }
    pieces.push_back(std::move(points));
  }
  if (o.merge_growth > 0)
    MergeCompact(c, plane, e1, e2, piece, o.merge_growth, o.merge_top_m, &pieces);
  if (o.merge_occluded) MergeOccluded(c, plane, o, focal_px, &pieces);
  if (o.split_stacked) SplitStacked(c, plane, e1, e2, o, focal_px, &pieces);
  std::vector<ObjectProposal> out;
  for (std::vector<int>& points : pieces) {
    if (static_cast<int>(points.size()) < o.min_points) continue;
    std::vector<std::vector<int>> parts;
    if (o.split_concave) {
      parts = SplitConcave(c, points, o);
    } else {
      parts.push_back(std::move(points));
    }
    for (std::vector<int>& part : parts) {
      if (static_cast<int>(part.size()) < o.min_points) continue;
      ObjectProposal p;
      p.support = support;
      p.points = std::move(part);
      std::sort(p.points.begin(), p.points.end());
      double lo1 = std::numeric_limits<double>::infinity(), hi1 = -lo1, lo2 = lo1, hi2 = -lo1;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int i : p.points) {
        const Eigen::Vector3d x = c.Point(i);
        sum += x;
        p.height_m = std::max(p.height_m, n.dot(x) + plane.offset);
        lo1 = std::min(lo1, x.dot(e1)), hi1 = std::max(hi1, x.dot(e1));
        lo2 = std::min(lo2, x.dot(e2)), hi2 = std::max(hi2, x.dot(e2));
      }
      p.centroid = sum / static_cast<double>(p.points.size());
      p.footprint_m = Eigen::Vector2d(hi1 - lo1, hi2 - lo2);
      out.push_back(std::move(p));
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const ObjectProposal& a, const ObjectProposal& b) {
    return a.points.size() > b.points.size();
  });
  return out;
}

}  // namespace hsm::perception
