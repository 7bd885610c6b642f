#include "hsm/perception/object_proposals.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "hsm/core/error.h"

namespace hsm::perception {

void ObjectProposalOptions::Check() const {
  HSM_CHECK(std::isfinite(min_height_m) && min_height_m > 0, ConfigError,
            "objects.min_height_m must be > 0, got ", min_height_m);
  HSM_CHECK(std::isfinite(max_height_m) && max_height_m > min_height_m, ConfigError,
            "objects.max_height_m must be above objects.min_height_m, got ", max_height_m);
  HSM_CHECK(std::isfinite(gap_m) && gap_m > 0, ConfigError, "objects.gap_m must be > 0, got ",
            gap_m);
  HSM_CHECK(min_points > 0, ConfigError, "objects.min_points must be > 0, got ", min_points);
}

Json ObjectProposalOptions::ToJson() const {
  return {{"min_height_m", min_height_m},
          {"max_height_m", max_height_m},
          {"gap_m", gap_m},
          {"min_points", min_points}};
}

void ReadObjectProposalOptions(const Config& c, ObjectProposalOptions* o) {
  c.Get("min_height_m", &o->min_height_m);
  c.Get("max_height_m", &o->max_height_m);
  c.Get("gap_m", &o->gap_m);
  c.Get("min_points", &o->min_points);
  o->Check();
}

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
  std::vector<ObjectProposal> out;
  for (size_t start = 0; start < c.size(); ++start) {
    if (!cand[start] || piece[start] >= 0) continue;
    ObjectProposal p;
    p.support = support;
    const int id = static_cast<int>(out.size());
    stack.assign(1, static_cast<int>(start));
    piece[start] = id;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      p.points.push_back(i);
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
    if (static_cast<int>(p.points.size()) < o.min_points) {
      for (int i : p.points) piece[i] = std::numeric_limits<int>::max();  // done, not kept
      continue;
    }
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
  std::stable_sort(out.begin(), out.end(), [](const ObjectProposal& a, const ObjectProposal& b) {
    return a.points.size() > b.points.size();
  });
  return out;
}

}  // namespace hsm::perception
