#pragma once
// The proximity index of thesis §2.2.2 (eq. 2.2-2.4) and the mean proximity of §2.5 (eq. 2.14).
//
// Reading of the thesis: N(x; sigma) is a zero-mean Gaussian whose *standard deviation* is sigma
// (the thesis says "variance sigma", but sigma_d is a distance in metres, and the usual symbol
// meaning keeps the units right). eta makes the maximum 1, so every Gaussian enters as
// exp(-x^2 / (2 sigma^2)) and prox is in [0, 1], 1 for two people at the same place facing each
// other (the limit of eq. 2.3).
#include <Eigen/Core>
#include <optional>
#include <span>

#include "hsm/geometry/pose.h"

namespace hsm::geometry {

struct ProximityOptions {
  double sigma_d_m = 1.0;                   // sigma_d of eq. 2.3: distance scale, metres (> 0)
  double sigma_a_rad = 0.7853981633974483;  // sigma_a of eq. 2.3, radians (> 0); pi / 4
  void Check() const;                       // ConfigError naming the bad field
};

// An oriented party (a person) or an object with or without an orientation.
struct Party {
  double x = 0, y = 0;          // metres
  std::optional<double> theta;  // heading, radians; absent: no clear orientation
};

// Eq. 2.2: ang_dist(p_i, p_j) = |wrap_to_pi(atan2(y_i - y_j, x_i - x_j) - theta_j)|, how far p_j's
// heading turns away from the direction towards p_i, in [0, pi]. Not symmetric. Two parties at
// the same place give 0 (p_j faces p_i by convention).
double AngularDistance(const Pose2& p_i, const Pose2& p_j);

// Eq. 2.3: prox = eta N(dist; sigma_d) N(ang_dist(p_i, p_j); sigma_a) N(ang_dist(p_j, p_i);
// sigma_a), symmetric in i and j, in [0, 1].
double Proximity(const Pose2& p_i, const Pose2& p_j, const ProximityOptions& o);

// Eq. 2.4, the degenerate form for a party j without orientation (an object such as a bottle):
// prox = eta N(dist; sigma_d) N(ang_dist(j, i); sigma_a), using only p_i's heading.
double ProximityToUnoriented(const Pose2& p_i, const Eigen::Vector2d& j, const ProximityOptions& o);

// The general form: eq. 2.3 when both parties have a heading, eq. 2.4 when one has, and the
// distance term alone when neither has.
double Proximity(const Party& a, const Party& b, const ProximityOptions& o);

// Eq. 2.14: mprox = mean over the parties p_i of max_{j != i} prox(p_i, p_j). Fewer than two
// parties: 0 (nobody to interact with).
double MeanProximity(std::span<const Party> parties, const ProximityOptions& o);

}  // namespace hsm::geometry
