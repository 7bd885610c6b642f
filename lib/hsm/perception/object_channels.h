#pragma once
// The input maps of the object descriptors of thesis §2.3.1, from one view of an object: an
// organised cloud of the crop around it (camera optical frame, metres; rgb when there is colour;
// label non-zero on the object's pixels, its mask, or every valid pixel when label is empty).
//
//   depth map      the crop's depth (z, metres), holes filled with the deepest valid depth of
//                  the crop (background, not a false edge at the camera), resized so that its
//                  longer side is image_px;
//   intensity map  the crop's grey level (0..1) at the same size;
//   spin map       spin images (§2.3.1.1; Johnson and Hebert 1999) on a grid over the crop: at
//                  the object's point nearest each cell centre, with the normal of the points
//                  within normal_radius_m (PCA), the 2-D histogram of the object's points q
//                  around p by (alpha, beta) = (distance from the normal's line, height along
//                  it) within radius_m: width x width bins (alpha in [0, r), beta in [-r, r)),
//                  bilinear votes, divided by the number of points that voted (the average
//                  pooling "in a spinning manner" of Fig. 2-4). The spin images are rotation
//                  invariant about the normal, so the map describes shape, not the view's roll.
//                  Cells without an object point are invalid.
// The depth and intensity maps are whitened as §4.1.1.1 says: every pixel minus the mean of its
// 9 x 9 window, divided by the larger of that window's and the whole map's standard deviation;
// each spin image likewise by its own mean and the larger of its own and the whole map's
// standard deviation. Object points are subsampled to max_points (every k-th) for the spin map.
#include <cstdint>
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/io/pcd.h"

namespace hsm::perception {

struct ChannelMap {
  int width = 0, height = 0, depth = 0;  // cells and values per cell
  std::vector<float> v;                  // width * height * depth, row-major, cell after cell
  std::vector<uint8_t> valid;            // width * height
  const float* cell(int x, int y) const {
    return v.data() + (static_cast<size_t>(y) * width + x) * depth;
  }
};

struct ObjectChannelOptions {
  int image_px = 64;            // the depth and intensity maps' longer side (thesis: 151)
  int whiten_px = 9;            // the whitening window (odd)
  int spin_grid = 24;           // the spin map's cells along the crop's longer side
  int spin_width = 16;          // w_s, bins per axis (thesis 16)
  double spin_radius_m = 0.05;  // r_s (thesis 5 cm)
  double normal_radius_m = 0.015;
  int max_points = 1500;  // object points kept for the spin map
  void Check() const;     // ConfigError naming recognition.<key>
  Json ToJson() const;
  static ObjectChannelOptions FromJson(const Json& j);
};

// The view of an object in an organised cloud: the box of its points (indices, row * width +
// column), margin_px wider on each side (within the cloud), every point of the box kept, label 1
// on the object's valid points and 0 elsewhere. DataError when the cloud is not organised or
// none of the points is valid.
io::PointCloud ObjectCrop(const io::PointCloud& cloud, const std::vector<int>& points,
                          int margin_px, const std::string& name);

// DataError (naming `name`) when the view is not organised, or has no valid object point.
ChannelMap DepthMap(const io::PointCloud& view, const ObjectChannelOptions& o,
                    const std::string& name);
// DataError when the view has no colour.
ChannelMap IntensityMap(const io::PointCloud& view, const ObjectChannelOptions& o,
                        const std::string& name);
ChannelMap SpinMap(const io::PointCloud& view, const ObjectChannelOptions& o,
                   const std::string& name);

// The spin image (width x width values, alpha along a row, beta down the columns: row 0 is
// beta = +r) of points around p with unit normal n, normalised by the votes; returns the votes.
int SpinImage(const std::vector<float>& xyz, const float p[3], const float n[3], int width,
              double radius_m, float* out);

}  // namespace hsm::perception
