#pragma once
// The Viewpoint Feature Histogram (VFH; Rusu, Bradski, Thibaux, Hsu, IROS 2010), the baseline of
// thesis Table 4-1, computed by PCL (libhsm_pcl.so, loaded on first use) as PCL's own recognition
// tutorial configures it: normals from all neighbours within 3 cm, VFHEstimation with its
// defaults (normalised bins, 308 values), the viewpoint the camera. The object's points (label
// non-zero, or every valid point when the view has no label) are first thinned to max_points
// (every k-th; thesis §4.1.1.1: "downsampled to approximately 3000 points").
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/io/pcd.h"

namespace hsm::perception {

struct VfhOptions {
  double normal_radius_m = 0.03;
  int max_points = 3000;
  void Check() const;  // ConfigError naming vfh.<key>
  Json ToJson() const;
  static VfhOptions FromJson(const Json& j);
};

inline constexpr int kVfhSize = 308;

// DataError naming `name` when the view has fewer than 10 object points or PCL fails.
std::vector<float> ComputeVfh(const io::PointCloud& view, const VfhOptions& o,
                              const std::string& name);

}  // namespace hsm::perception
