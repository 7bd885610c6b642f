#pragma once
// The HOG descriptor of Dalal and Triggs, as OpenCV's cv::HOGDescriptor computes it, behind a
// small C interface in a shared library of its own, libhsm_hog.so (plugin/hog_opencv.cc),
// loaded the first time a descriptor is made. OpenCV's objdetect module, where the descriptor
// lives, brings its DNN module and protobuf with it: about 5 MB and 5 ms at every start of a
// program that links it, which only the HOG commands (`hsm train hog`, `hsm extract rgbd`) need.
//
// The library is looked for in $HSM_PLUGIN_DIR (when set), beside the running executable, in
// <executable's folder>/../lib/hsm, then on the dynamic loader's path.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace hsm::perception {

class HogDescriptor {
 public:
  // A window of window_w x window_h pixels, blocks of 2 x 2 cells of cell_px pixels with a
  // stride of one cell, `bins` unsigned orientation bins (OpenCV's other defaults: L2-Hys
  // normalisation at 0.2, no gamma correction, the Gaussian block window). IoError when
  // libhsm_hog.so cannot be loaded (the message names where it was looked for).
  HogDescriptor(int window_w, int window_h, int cell_px, int bins);
  ~HogDescriptor();
  HogDescriptor(const HogDescriptor&) = delete;
  HogDescriptor& operator=(const HogDescriptor&) = delete;

  // Values per window: ((w - 2c) / c + 1) ((h - 2c) / c + 1) 4 bins.
  int size() const { return size_; }
  static int SizeOf(int window_w, int window_h, int cell_px, int bins) {
    return ((window_w - 2 * cell_px) / cell_px + 1) * ((window_h - 2 * cell_px) / cell_px + 1) * 4 *
           bins;
  }
  // The descriptor of `window` (CV_8UC1, window_w x window_h) into *out (resized to size()).
  // DataError on another type or size. Thread-safe.
  void Compute(const cv::Mat& window, std::vector<float>* out) const;

  // Where libhsm_hog.so was loaded from (loads it when it was not yet).
  static std::string LibraryPath();

 private:
  int window_w_, window_h_, size_;
  const void* plugin_ = nullptr;  // the loaded library's entry points
  void* handle_ = nullptr;        // the library's descriptor
};

}  // namespace hsm::perception
