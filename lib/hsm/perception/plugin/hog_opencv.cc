// libhsm_hog.so: OpenCV's HOG descriptor behind the C interface that hog_descriptor.cc loads.
// Built as its own shared library so that only the programs that compute HOG features load
// OpenCV's objdetect module (and its DNN module and protobuf).
#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <opencv2/objdetect.hpp>
#include <vector>

namespace {

void Message(char* err, size_t len, const char* what) {
  if (err && len > 0) std::snprintf(err, len, "%s", what);
}

}  // namespace

extern "C" {

// The interface version: hog_descriptor.cc refuses a library of another.
__attribute__((visibility("default"))) int hsm_hog_version() { return 1; }

// A descriptor for window_w x window_h windows, blocks of 2 x 2 cells of cell_px, stride one
// cell, `bins` bins; null (message in err) on failure. *size gets its length.
__attribute__((visibility("default"))) void* hsm_hog_create(int window_w, int window_h, int cell_px,
                                                            int bins, long* size, char* err,
                                                            size_t err_len) {
  try {
    auto* hog =
        new cv::HOGDescriptor(cv::Size(window_w, window_h), cv::Size(2 * cell_px, 2 * cell_px),
                              cv::Size(cell_px, cell_px), cv::Size(cell_px, cell_px), bins);
    *size = static_cast<long>(hog->getDescriptorSize());
    return hog;
  } catch (const std::exception& e) {
    Message(err, err_len, e.what());
    return nullptr;
  }
}

__attribute__((visibility("default"))) void hsm_hog_destroy(void* hog) {
  delete static_cast<cv::HOGDescriptor*>(hog);
}

// The descriptor of an 8-bit grey window (rows x cols, `step` bytes per row) into out[0..len);
// 0 on success, else 1 (message in err).
__attribute__((visibility("default"))) int hsm_hog_compute(const void* hog,
                                                           const unsigned char* data, int rows,
                                                           int cols, size_t step, float* out,
                                                           long len, char* err, size_t err_len) {
  try {
    const cv::Mat window(rows, cols, CV_8UC1, const_cast<unsigned char*>(data), step);
    std::vector<float> h;
    static_cast<const cv::HOGDescriptor*>(hog)->compute(window, h);
    if (static_cast<long>(h.size()) != len) {
      Message(err, err_len, "the descriptor has another length than announced");
      return 1;
    }
    std::copy(h.begin(), h.end(), out);
    return 0;
  } catch (const std::exception& e) {
    Message(err, err_len, e.what());
    return 1;
  }
}

}  // extern "C"
