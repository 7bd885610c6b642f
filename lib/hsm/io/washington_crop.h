#pragma once
// The Washington RGB-D Object Dataset's crop format (Lai, Bo, Ren, Fox, ICRA 2011): one view of
// an object is four files sharing a prefix, <category>_<instance>_<video>_<frame>_
//   crop.png       colour crop, 8-bit RGB
//   depthcrop.png  depth crop of the same size, 16-bit, millimetres, 0 = no reading
//   maskcrop.png   the object's mask, same size, non-zero = object
//   loc.txt        "X,Y": the crop's top-left corner (column, row) in the 640 x 480 frame
// A view becomes an organised cloud of the crop's size in the camera's optical frame (x right,
// y down, z forward, metres): z = depth / 1000, x = (X + c - cx) z / f, y = (Y + r - cy) z / f
// for the crop's pixel (c, r), with the data set authors' intrinsics (their depthToCloud.m:
// f = 570.3 px, centre (320, 240)). Without the loc offset every point would move (at 0.75 m a
// crop at (276, 212) lands 0.36 m left and 0.28 m up). A missing reading is a NaN point;
// `label` is 1 on the mask, 0 elsewhere.
#include <string>
#include <vector>

#include "hsm/io/pcd.h"

namespace hsm::io {

struct WashingtonIntrinsics {
  double f_px = 570.3;
  double cx_px = 320, cy_px = 240;
};

struct WashingtonView {
  std::string prefix;              // the path without "crop.png" etc. (ends in '_')
  std::string category, instance;  // e.g. "apple", "apple_1"
  int video = 0, frame = 0;
  int x0 = 0, y0 = 0;  // loc.txt
  PointCloud cloud;    // organised, the crop's size; rgb and label (mask) filled
};

// One view from its prefix (".../apple_1_2_101_"). DataError naming the file when a file is
// missing, does not decode, has another size than the depth crop, or loc.txt is not "X,Y"
// inside the frame; the name must be <category>_<instance>_<video>_<frame>_.
WashingtonView ReadWashingtonView(const std::string& prefix, const WashingtonIntrinsics& k = {});

// The prefixes of every view under `root` (recursively: files named *_depthcrop.png), sorted.
// DataError when there is none.
std::vector<std::string> FindWashingtonViews(const std::string& root);

}  // namespace hsm::io
