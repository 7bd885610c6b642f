#pragma once
// HOG features of a detected person (thesis §2.4.1, Fig. 2-8; §4.1.2.3): the histogram of
// oriented gradients of Dalal and Triggs (OpenCV's HOGDescriptor, loaded from libhsm_hog.so:
// hog_descriptor.h), on a crop around the person's box, computed on the depth image and on the
// intensity image.
//
// The crop: the detection's box, widened or heightened about its centre to the window's aspect
// (window_w : window_h), clipped to the image and resized to the window. The thesis' cells are
// 16 x 16 pixels (on a 64 x 128 window: 2 x 2-cell blocks with a one-cell stride, 21 blocks of
// 4 cells of `bins` orientations = 756 values per channel).
//   depth     the body's pixels (the detection's mask) as 128 + 255 (z - median z) /
//             depth_range_m, clamped to [1, 255]; every other pixel 0, so the silhouette and
//             the relief of the body both make gradients;
//   intensity the grey image (the colour image converted), unmasked, as the thesis did.
// channels "depth", "intensity" or "both" (depth first, then intensity).
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/perception/depth_human_detection.h"
#include "hsm/perception/hog_descriptor.h"

namespace hsm::perception {

struct HogOptions {
  int window_w = 64, window_h = 128;  // the crop is resized to this (multiples of cell_px)
  int cell_px = 16;                   // the thesis' 16 x 16 cells; blocks are 2 x 2 cells
  int bins = 9;                       // orientation bins over 0-180 degrees
  std::string channels = "both";      // "depth", "intensity" or "both"
  double depth_range_m = 0.6;         // metres of relief mapped onto the 8-bit range
  void Check() const;                 // ConfigError naming hog.<key>
  int Dim() const;                    // values per detection (no descriptor needs loading)
  Json ToJson() const;
  static HogOptions FromJson(const Json& j);  // DataError on a bad layout
};
void ReadHogOptions(const Config& c, HogOptions* o);

class HogExtractor {
 public:
  // IoError when the HOG library cannot be loaded (hog_descriptor.h).
  explicit HogExtractor(const HogOptions& o = {});
  const HogOptions& options() const { return o_; }
  int dim() const;  // values per detection
  // The features of one detection. depth_m CV_32FC1 metres; image CV_8UC3 (BGR) or CV_8UC1 of
  // the same size (may be empty when channels is "depth"). DataError on bad sizes or types.
  void Compute(const cv::Mat& depth_m, const cv::Mat& image, const HumanDetection& d,
               std::vector<float>* out) const;
  // The window-sized crops Compute describes (CV_8UC1), for pictures and tests.
  cv::Mat DepthCrop(const cv::Mat& depth_m, const HumanDetection& d) const;
  cv::Mat IntensityCrop(const cv::Mat& image, const HumanDetection& d) const;

 private:
  cv::Rect Window(const cv::Rect& box, const cv::Size& image) const;
  HogOptions o_;
  bool depth_ = true, intensity_ = true;
  std::shared_ptr<const HogDescriptor> hog_;  // shared by copies
};

// The view-angle segment (Fig. 4-5) of a camera seeing a person from azimuth `view_deg`
// (degrees, 0 = in front of the person, counter-clockwise seen from above): segments of 360 /
// segments degrees centred on 0, 45, 90, ... for 8 segments.
int ViewSegment(double view_deg, int segments = 8);

}  // namespace hsm::perception
