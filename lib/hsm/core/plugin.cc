#include "hsm/core/plugin.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <vector>

#include "hsm/core/error.h"

namespace hsm {
namespace {

std::string ExecutableDir() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  const std::string exe(buf, static_cast<size_t>(n));
  const size_t slash = exe.rfind('/');
  return slash == std::string::npos ? "" : exe.substr(0, slash);
}

}  // namespace

void* PluginSymbol(const PluginLibrary& lib, const char* name) {
  void* s = ::dlsym(lib.handle, name);
  HSM_CHECK(s != nullptr, IoError, lib.path, ": no symbol ", name, " (not an hsm plugin?)");
  return s;
}

PluginLibrary OpenPlugin(const char* library, const char* version_symbol, int version,
                         const std::string& purpose) {
  std::vector<std::string> candidates;
  if (const char* dir = std::getenv("HSM_PLUGIN_DIR"); dir && *dir)
    candidates.push_back(std::string(dir) + "/" + library);
  const std::string exe_dir = ExecutableDir();
  if (!exe_dir.empty()) {
    candidates.push_back(exe_dir + "/" + library);
    candidates.push_back(exe_dir + "/../lib/hsm/" + library);
  }
  candidates.push_back(library);  // the dynamic loader's own search path
  std::string tried;
  for (const std::string& c : candidates) {
    void* handle = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = ::dlerror();
      tried += "\n  " + c + ": " + (e ? e : "not found");
      continue;
    }
    PluginLibrary lib{handle, c};
    const int v = PluginFunction<int (*)()>(lib, version_symbol)();
    HSM_CHECK(v == version, IoError, c, ": plugin interface ", v, ", this hsm needs ", version,
              " (rebuild hsm)");
    return lib;  // never unloaded: what it made may live until exit
  }
  throw IoError(purpose + " need " + library +
                " (built beside the hsm binary; set HSM_PLUGIN_DIR to its folder), tried:" + tried);
}

}  // namespace hsm
