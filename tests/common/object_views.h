#pragma once
// Synthetic object views for the recognition tests: organised crops (f = 570 px) of a sphere or
// of a flat disc tilted towards the camera, in front of a wall 0.2 m behind; label 1 on the
// object; colour red on a sphere, blue on a disc, grey wall.
#include <Eigen/Core>
#include <cmath>

#include "hsm/io/pcd.h"

namespace hsm::testing {

inline io::PointCloud ObjectView(bool sphere, double r, double z0, double tilt, int w = 48,
                                 int h = 48) {
  io::PointCloud c;
  c.width = w;
  c.height = h;
  const double f = 570;
  const Eigen::Vector3d centre(0, 0, z0);
  const Eigen::Vector3d n = Eigen::Vector3d(0, std::sin(tilt), -std::cos(tilt)).normalized();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3d u =
          Eigen::Vector3d((x - w / 2.0 + 0.5) / f, (y - h / 2.0 + 0.5) / f, 1).normalized();
      double t = (z0 + 0.2) / u.z();
      uint32_t label = 0;
      if (sphere) {
        const double b = u.dot(centre), disc = b * b - (centre.squaredNorm() - r * r);
        if (disc >= 0) t = b - std::sqrt(disc), label = 1;
      } else {
        const double td = n.dot(centre) / n.dot(u);
        if ((td * u - centre).norm() <= r) t = td, label = 1;
      }
      const Eigen::Vector3d p = t * u;
      c.xyz.insert(c.xyz.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()),
                                 static_cast<float>(p.z())});
      const uint32_t shade = static_cast<uint32_t>(128 + 100 * u.y());
      c.rgb.push_back(label ? (sphere ? (shade << 16) : shade) : 0x808080u);
      c.label.push_back(label);
    }
  }
  return c;
}

}  // namespace hsm::testing
