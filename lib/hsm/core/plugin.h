#pragma once
// Shared libraries of hsm that only some commands need (plugin/: OpenCV's HOG descriptor, PCL's
// plane segmentation and VFH), so that no other program pays their start-up cost: loaded with
// dlopen the first time they are used and never unloaded.
//
// A library is looked for in $HSM_PLUGIN_DIR (when set), beside the running executable, in
// <executable's folder>/../lib/hsm, then on the dynamic loader's path.
#include <string>

namespace hsm {

struct PluginLibrary {
  void* handle = nullptr;
  std::string path;  // where it was found
};

// Opens `library` (e.g. "libhsm_hog.so"), checks that `version_symbol` (an int() function)
// returns `version`, and returns it. IoError naming every place tried and `purpose` ("HOG
// features") when it cannot be opened, or naming the library when its version differs.
PluginLibrary OpenPlugin(const char* library, const char* version_symbol, int version,
                         const std::string& purpose);

// PCL's plugin (plugin/pcl_plugin.cc: plane segmentation and VFH), its version function and the
// interface version this build expects.
inline constexpr const char* kPclPlugin = "libhsm_pcl.so";
inline constexpr const char* kPclPluginVersion = "hsm_pcl_version";
inline constexpr int kPclPluginInterface = 2;

// A symbol of an opened library; IoError naming the library when it has none.
void* PluginSymbol(const PluginLibrary& lib, const char* name);
template <typename F>
F PluginFunction(const PluginLibrary& lib, const char* name) {
  return reinterpret_cast<F>(PluginSymbol(lib, name));
}

}  // namespace hsm
