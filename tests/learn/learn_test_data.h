#pragma once
// Seeded synthetic data sets for the learn tests.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/learn/matrix.h"

namespace hsm::learn::testdata {

// A standard normal draw (Box-Muller on Rng's uniforms, so the same on every platform).
inline double Normal(Rng& rng) {
  const double u1 = 1.0 - rng.Uniform01();  // (0, 1]
  const double u2 = rng.Uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// "p<i>" (built with append: GCC 12 warns falsely on "literal" + std::string).
inline std::string GroupName(int i) {
  std::string s = "p";
  s.append(std::to_string(i));
  return s;
}

struct Data {
  Matrix x;
  std::vector<int> y;
  std::vector<std::string> groups;
};

// `per_class` points around each centre with isotropic std `sigma`, classes in turn (0, 1, ...,
// 0, 1, ...); groups "p0".."p<n_groups-1>" assigned round-robin over the points of each class.
inline Data Blobs(const std::vector<std::vector<double>>& centres, int per_class, double sigma,
                  uint64_t seed, int n_groups = 1) {
  Rng rng(seed);
  const int k = static_cast<int>(centres.size());
  const int d = static_cast<int>(centres[0].size());
  Data out;
  out.x = Matrix(k * per_class, d);
  int row = 0;
  for (int i = 0; i < per_class; ++i) {
    for (int c = 0; c < k; ++c, ++row) {
      for (int j = 0; j < d; ++j) out.x(row, j) = centres[c][j] + sigma * Normal(rng);
      out.y.push_back(c);
      out.groups.push_back(GroupName(i % n_groups));
    }
  }
  return out;
}

// Three 2-D blobs at (0, 0), (3, 0), (0, 3).
inline Data ThreeBlobs(int per_class, double sigma, uint64_t seed, int n_groups = 1) {
  return Blobs({{0, 0}, {3, 0}, {0, 3}}, per_class, sigma, seed, n_groups);
}

}  // namespace hsm::learn::testdata
