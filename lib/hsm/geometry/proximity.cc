#include "hsm/geometry/proximity.h"

#include <algorithm>
#include <cmath>

#include "hsm/core/error.h"

namespace hsm::geometry {
namespace {

// eta N(x; sigma) with eta = 1 / N(0; sigma): the Gaussian scaled to a maximum of 1.
double UnitGaussian(double x, double sigma) { return std::exp(-0.5 * (x / sigma) * (x / sigma)); }

double AngularDistanceTo(double xi, double yi, double xj, double yj, double theta_j) {
  const double dx = xi - xj, dy = yi - yj;
  if (dx == 0 && dy == 0) return 0.0;
  return std::abs(WrapToPi(std::atan2(dy, dx) - theta_j));  // eq. 2.2
}

}  // namespace

void ProximityOptions::Check() const {
  HSM_CHECK(std::isfinite(sigma_d_m) && sigma_d_m > 0, ConfigError,
            "proximity sigma_d_m must be a positive number of metres, got ", sigma_d_m);
  HSM_CHECK(std::isfinite(sigma_a_rad) && sigma_a_rad > 0, ConfigError,
            "proximity sigma_a_rad must be a positive number of radians, got ", sigma_a_rad);
}

double AngularDistance(const Pose2& p_i, const Pose2& p_j) {
  return AngularDistanceTo(p_i.x, p_i.y, p_j.x, p_j.y, p_j.theta);
}

double Proximity(const Pose2& p_i, const Pose2& p_j, const ProximityOptions& o) {
  const double d = std::hypot(p_i.x - p_j.x, p_i.y - p_j.y);
  return UnitGaussian(d, o.sigma_d_m) * UnitGaussian(AngularDistance(p_i, p_j), o.sigma_a_rad) *
         UnitGaussian(AngularDistance(p_j, p_i), o.sigma_a_rad);  // eq. 2.3
}

double ProximityToUnoriented(const Pose2& p_i, const Eigen::Vector2d& j,
                             const ProximityOptions& o) {
  const double d = std::hypot(p_i.x - j.x(), p_i.y - j.y());
  // Eq. 2.4: only ang_dist(j, i), the person's heading against the direction to j.
  return UnitGaussian(d, o.sigma_d_m) *
         UnitGaussian(AngularDistanceTo(j.x(), j.y(), p_i.x, p_i.y, p_i.theta), o.sigma_a_rad);
}

double Proximity(const Party& a, const Party& b, const ProximityOptions& o) {
  if (a.theta && b.theta) return Proximity(Pose2{a.x, a.y, *a.theta}, Pose2{b.x, b.y, *b.theta}, o);
  if (a.theta) return ProximityToUnoriented(Pose2{a.x, a.y, *a.theta}, {b.x, b.y}, o);
  if (b.theta) return ProximityToUnoriented(Pose2{b.x, b.y, *b.theta}, {a.x, a.y}, o);
  return UnitGaussian(std::hypot(a.x - b.x, a.y - b.y), o.sigma_d_m);
}

double MeanProximity(std::span<const Party> parties, const ProximityOptions& o) {
  const size_t n = parties.size();
  if (n < 2) return 0.0;
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    double best = 0;
    for (size_t j = 0; j < n; ++j)
      if (j != i) best = std::max(best, Proximity(parties[i], parties[j], o));
    sum += best;
  }
  return sum / static_cast<double>(n);  // eq. 2.14
}

}  // namespace hsm::geometry
