#include "hsm/perception/hog_descriptor.h"

#include <memory>
#include <mutex>

#include "hsm/core/error.h"
#include "hsm/core/plugin.h"

namespace hsm::perception {
namespace {

struct Plugin {
  std::string path;
  void* (*create)(int, int, int, int, long*, char*, size_t) = nullptr;
  void (*destroy)(void*) = nullptr;
  int (*compute)(const void*, const unsigned char*, int, int, size_t, float*, long, char*,
                 size_t) = nullptr;
};

Plugin Load() {
  const PluginLibrary lib = OpenPlugin("libhsm_hog.so", "hsm_hog_version", 1, "HOG features");
  Plugin p;
  p.path = lib.path;
  p.create = PluginFunction<decltype(p.create)>(lib, "hsm_hog_create");
  p.destroy = PluginFunction<decltype(p.destroy)>(lib, "hsm_hog_destroy");
  p.compute = PluginFunction<decltype(p.compute)>(lib, "hsm_hog_compute");
  return p;
}

const Plugin& GetPlugin() {
  static std::mutex mu;
  static std::unique_ptr<Plugin> plugin;
  std::lock_guard<std::mutex> lock(mu);
  if (!plugin) plugin = std::make_unique<Plugin>(Load());  // a failed load is tried again
  return *plugin;
}

}  // namespace

HogDescriptor::HogDescriptor(int window_w, int window_h, int cell_px, int bins)
    : window_w_(window_w), window_h_(window_h), size_(SizeOf(window_w, window_h, cell_px, bins)) {
  const Plugin& p = GetPlugin();
  plugin_ = &p;
  char err[512] = {};
  long n = 0;
  handle_ = p.create(window_w, window_h, cell_px, bins, &n, err, sizeof err);
  HSM_CHECK(handle_ != nullptr, DataError, "HOG descriptor ", window_w, "x", window_h, ", cells ",
            cell_px, ", ", bins, " bins: ", err);
  if (n != size_) {
    p.destroy(handle_);
    throw DataError(
        internal::Concat("HOG descriptor: ", p.path, " gives ", n, " values, expected ", size_));
  }
}

HogDescriptor::~HogDescriptor() {
  if (handle_) static_cast<const Plugin*>(plugin_)->destroy(handle_);
}

void HogDescriptor::Compute(const cv::Mat& window, std::vector<float>* out) const {
  HSM_CHECK(window.type() == CV_8UC1 && window.cols == window_w_ && window.rows == window_h_,
            DataError, "HOG: the window must be CV_8UC1 of ", window_w_, "x", window_h_, ", got ",
            window.cols, "x", window.rows, " of type ", window.type());
  out->resize(static_cast<size_t>(size_));
  char err[512] = {};
  HSM_CHECK(static_cast<const Plugin*>(plugin_)->compute(handle_, window.data, window.rows,
                                                         window.cols, window.step[0], out->data(),
                                                         size_, err, sizeof err) == 0,
            DataError, "HOG: ", err);
}

std::string HogDescriptor::LibraryPath() { return GetPlugin().path; }

}  // namespace hsm::perception
