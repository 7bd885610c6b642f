#include "hsm/perception/hog_descriptor.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <memory>
#include <mutex>

#include "hsm/core/error.h"

namespace hsm::perception {
namespace {

constexpr const char* kLibrary = "libhsm_hog.so";

struct Plugin {
  std::string path;
  int (*version)() = nullptr;
  void* (*create)(int, int, int, int, long*, char*, size_t) = nullptr;
  void (*destroy)(void*) = nullptr;
  int (*compute)(const void*, const unsigned char*, int, int, size_t, float*, long, char*,
                 size_t) = nullptr;
};

std::string ExecutableDir() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  const std::string exe(buf, static_cast<size_t>(n));
  const size_t slash = exe.rfind('/');
  return slash == std::string::npos ? "" : exe.substr(0, slash);
}

template <typename F>
F Symbol(void* lib, const char* name, const std::string& path) {
  void* s = ::dlsym(lib, name);
  HSM_CHECK(s != nullptr, IoError, path, ": no symbol ", name, " (not an hsm HOG library?)");
  return reinterpret_cast<F>(s);
}

Plugin Load() {
  std::vector<std::string> candidates;
  if (const char* dir = std::getenv("HSM_PLUGIN_DIR"); dir && *dir)
    candidates.push_back(std::string(dir) + "/" + kLibrary);
  const std::string exe_dir = ExecutableDir();
  if (!exe_dir.empty()) {
    candidates.push_back(exe_dir + "/" + kLibrary);
    candidates.push_back(exe_dir + "/../lib/hsm/" + kLibrary);
  }
  candidates.push_back(kLibrary);  // the dynamic loader's own search path
  std::string tried;
  for (const std::string& c : candidates) {
    void* lib = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      const char* e = ::dlerror();
      tried += "\n  " + c + ": " + (e ? e : "not found");
      continue;
    }
    Plugin p;
    p.path = c;
    p.version = Symbol<int (*)()>(lib, "hsm_hog_version", c);
    HSM_CHECK(p.version() == 1, IoError, c, ": HOG library interface ", p.version(),
              ", this hsm needs 1 (rebuild hsm)");
    p.create = Symbol<decltype(p.create)>(lib, "hsm_hog_create", c);
    p.destroy = Symbol<decltype(p.destroy)>(lib, "hsm_hog_destroy", c);
    p.compute = Symbol<decltype(p.compute)>(lib, "hsm_hog_compute", c);
    return p;  // never unloaded: descriptors may live until exit
  }
  throw IoError(std::string("HOG features need ") + kLibrary +
                " (built beside the hsm binary; set HSM_PLUGIN_DIR to its folder), tried:" + tried);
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
