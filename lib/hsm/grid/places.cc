#include "hsm/grid/places.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>

#include "hsm/core/error.h"
#include "hsm/grid/occupancy_grid.h"

namespace hsm::grid {
namespace {

bool Finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Area centroid of a simple polygon; the vertex mean when its area is (nearly) zero.
Eigen::Vector2d PolygonCentroid(const std::vector<Eigen::Vector2d>& poly) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : poly) mean += p;
  mean /= static_cast<double>(poly.size());
  double area2 = 0;  // twice the signed area
  Eigen::Vector2d acc = Eigen::Vector2d::Zero();
  double scale = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    // Relative to the mean, for precision far from the origin.
    const Eigen::Vector2d a = poly[i] - mean, b = poly[(i + 1) % poly.size()] - mean;
    const double cross = a.x() * b.y() - b.x() * a.y();
    area2 += cross;
    acc += cross * (a + b);
    scale = std::max(scale, a.squaredNorm());
  }
  if (std::abs(area2) <= 1e-12 * scale) return mean;
  return mean + acc / (3.0 * area2);
}

// Even-odd rule; points on an edge may go either way.
bool InPolygon(const std::vector<Eigen::Vector2d>& poly, double x, double y) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

// Parses a non-negative decimal integer that is the whole of s.
std::optional<int> ParseIndex(std::string_view s) {
  if (s.empty() || s.front() < '0' || s.front() > '9') return std::nullopt;
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

PlaceSet PlaceSet::Named(std::vector<Place> places) {
  PlaceSet s;
  s.kind_ = Kind::kNamed;
  for (size_t i = 0; i < places.size(); ++i) {
    const Place& p = places[i];
    HSM_CHECK(!p.name.empty(), ConfigError, "places: place ", i, " has an empty name");
    HSM_CHECK(s.index_.emplace(p.name, static_cast<CellId>(i)).second, ConfigError,
              "places: duplicate place name '", p.name, "'");
    HSM_CHECK(!p.pose || (std::isfinite(p.pose->x) && std::isfinite(p.pose->y) &&
                          std::isfinite(p.pose->theta)),
              ConfigError, "places: place '", p.name, "' has a non-finite pose");
    for (const auto& v : p.polygon) {
      HSM_CHECK(Finite(v), ConfigError, "places: place '", p.name,
                "' has a non-finite polygon vertex");
    }
  }
  HSM_CHECK(places.size() <= static_cast<size_t>(std::numeric_limits<CellId>::max()), ConfigError,
            "places: too many places");
  s.places_ = std::move(places);
  return s;
}

PlaceSet PlaceSet::Named(const std::vector<std::string>& names) {
  std::vector<Place> places;
  places.reserve(names.size());
  for (const auto& n : names) places.push_back(Place{n, std::nullopt, {}});
  return Named(std::move(places));
}

PlaceSet PlaceSet::Grid(const OccupancyGrid& occupancy, double resolution_m) {
  const double occ_res = occupancy.resolution();
  HSM_CHECK(occupancy.width() > 0 && occupancy.height() > 0, ConfigError,
            "place grid: the occupancy grid is empty");
  HSM_CHECK(std::isfinite(resolution_m) && resolution_m > 0, ConfigError,
            "place grid: resolution must be a positive number of metres, got ", resolution_m);
  // A relative tolerance so that 0.05 read from two files compares equal.
  HSM_CHECK(
      resolution_m >= occ_res * (1 - 1e-9), ConfigError, "place grid: resolution ", resolution_m,
      " m is finer than the occupancy grid's ", occ_res, " m",
      occupancy.metadata().yaml_path.empty() ? "" : " (" + occupancy.metadata().yaml_path + ")");
  HSM_CHECK(
      geometry::WrapToPi(occupancy.origin().theta) == 0, ConfigError,
      "place grid: the occupancy grid's origin yaw is ", occupancy.origin().theta,
      " rad; place grids need an axis-aligned map (yaw 0)",
      occupancy.metadata().yaml_path.empty() ? "" : " (" + occupancy.metadata().yaml_path + ")");
  // Cells covering the extent; the small tolerance keeps 1000 * 0.05 / 0.5 at 100, not 101.
  auto cells = [&](int n) {
    return static_cast<int>(std::ceil(n * occ_res / resolution_m - 1e-9));
  };
  return Grid(occupancy.origin().position(), resolution_m, std::max(1, cells(occupancy.width())),
              std::max(1, cells(occupancy.height())));
}

PlaceSet PlaceSet::Grid(Eigen::Vector2d origin, double resolution_m, int width, int height) {
  HSM_CHECK(Finite(origin), ConfigError, "place grid: origin must be finite");
  HSM_CHECK(std::isfinite(resolution_m) && resolution_m > 0, ConfigError,
            "place grid: resolution must be a positive number of metres, got ", resolution_m);
  HSM_CHECK(width > 0 && height > 0 &&
                static_cast<long long>(width) * height <= std::numeric_limits<CellId>::max(),
            ConfigError, "place grid: bad size ", width, " x ", height);
  PlaceSet s;
  s.kind_ = Kind::kGrid;
  s.origin_ = origin;
  s.resolution_ = resolution_m;
  s.width_ = width;
  s.height_ = height;
  return s;
}

std::string PlaceSet::Name(CellId id) const {
  HSM_CHECK(id >= 0 && id < size(), DataError, "places: cell id ", id, " is not in [0, ", size(),
            ")");
  if (kind_ == Kind::kGrid) return std::to_string(Ix(id)) + "," + std::to_string(Iy(id));
  return places_[id].name;
}

std::optional<CellId> PlaceSet::Find(const std::string& name) const {
  if (kind_ == Kind::kNamed) {
    const auto it = index_.find(name);
    if (it == index_.end()) return std::nullopt;
    return it->second;
  }
  const size_t comma = name.find(',');
  if (comma == std::string::npos) return std::nullopt;
  const auto ix = ParseIndex(std::string_view(name).substr(0, comma));
  const auto iy = ParseIndex(std::string_view(name).substr(comma + 1));
  if (!ix || !iy || *ix >= width_ || *iy >= height_) return std::nullopt;
  return CellOf(*ix, *iy);
}

std::optional<CellId> PlaceSet::CellAt(double x, double y) const {
  if (kind_ == Kind::kGrid) {
    const double gx = (x - origin_.x()) / resolution_, gy = (y - origin_.y()) / resolution_;
    if (!(gx >= 0 && gy >= 0 && gx < width_ && gy < height_)) return std::nullopt;
    const int ix = static_cast<int>(std::floor(gx)), iy = static_cast<int>(std::floor(gy));
    if (ix >= width_ || iy >= height_) return std::nullopt;
    return CellOf(ix, iy);
  }
  // Named: the first place whose polygon contains the point.
  for (CellId id = 0; id < size(); ++id) {
    const auto& poly = places_[id].polygon;
    if (poly.size() >= 3 && InPolygon(poly, x, y)) return id;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector2d> PlaceSet::Center(CellId id) const {
  HSM_CHECK(id >= 0 && id < size(), DataError, "places: cell id ", id, " is not in [0, ", size(),
            ")");
  if (kind_ == Kind::kGrid) {
    return origin_ + resolution_ * Eigen::Vector2d(Ix(id) + 0.5, Iy(id) + 0.5);
  }
  const Place& p = places_[id];
  if (p.pose) return p.pose->position();
  if (!p.polygon.empty()) return PolygonCentroid(p.polygon);
  return std::nullopt;
}

}  // namespace hsm::grid
