#include "hsm/geometry/pose.h"

#include <cmath>

namespace hsm::geometry {

double WrapToPi(double a) {
  if (!std::isfinite(a)) return a;
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a < 0) a += 2 * M_PI;
  return a - M_PI;
}

}  // namespace hsm::geometry
