#include "hsm/core/limits.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "hsm/core/config.h"
#include "hsm/core/error.h"

namespace hsm {

namespace {

Limits& Current() {
  static Limits limits;
  return limits;
}

// The cgroup v2 memory.max of this process, in bytes (0 when none or unlimited).
double CgroupMemoryBytes() {
  std::ifstream cg("/proc/self/cgroup");
  std::string line, path;
  while (std::getline(cg, line))
    if (line.rfind("0::", 0) == 0) path = line.substr(3);
  if (path.empty()) return 0;
  std::ifstream max("/sys/fs/cgroup" + path + "/memory.max");
  std::string v;
  if (!(max >> v) || v == "max") return 0;
  try {
    return std::stod(v);
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

Limits Limits::FromConfig(const Config& c) {
  Limits l;
  const Config s = c.Child("limits");
  s.Get("max_memory_mb", &l.max_memory_mb);
  s.Get("max_image_pixels", &l.max_image_pixels);
  s.Get("max_mesh_seconds", &l.max_mesh_seconds);
  HSM_CHECK(l.max_mesh_seconds >= 0, ConfigError, s.Where("max_mesh_seconds"),
            "must be >= 0 (0: 60 s + 10 s per MB of the mesh file)");
  HSM_CHECK(l.max_memory_mb >= 0, ConfigError, s.Where("max_memory_mb"),
            "must be >= 0 (0: 80 % of this machine's memory)");
  HSM_CHECK(l.max_image_pixels >= 1, ConfigError, s.Where("max_image_pixels"), "must be >= 1");
  return l;
}

const Limits& CurrentLimits() { return Current(); }
void SetLimits(const Limits& limits) { Current() = limits; }

double DefaultMemoryLimitMb() {
  const double pages = static_cast<double>(::sysconf(_SC_PHYS_PAGES));
  const double page = static_cast<double>(::sysconf(_SC_PAGESIZE));
  double bytes = pages > 0 && page > 0 ? pages * page : 0;
  const double cg = CgroupMemoryBytes();
  if (cg > 0) bytes = bytes > 0 ? std::min(bytes, cg) : cg;
  return bytes > 0 ? 0.8 * bytes / 1e6 : 1e12;
}

double MemoryLimitMb() {
  const double set = Current().max_memory_mb;
  return set > 0 ? set : DefaultMemoryLimitMb();
}

namespace {

// Field `field` of /proc/<pid>/statm (0 the address space, 1 resident memory), MB.
double StatmMb(int pid, int field) {
  const std::string path = pid > 0 ? "/proc/" + std::to_string(pid) + "/statm" : "/proc/self/statm";
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return 0;
  long v[2] = {0, 0};
  const int n = std::fscanf(f, "%ld %ld", &v[0], &v[1]);
  std::fclose(f);
  return n == 2 ? static_cast<double>(v[field]) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / 1e6
                : 0;
}

}  // namespace

double ResidentMemoryMb(int pid) { return StatmMb(pid, 1); }
double AddressSpaceMb(int pid) { return StatmMb(pid, 0); }

std::string LimitHint(const std::string& key, double value) {
  return internal::Concat(" (limits.", key, " = ", value,
                          "; raise it under limits: in the --config file)");
}

void CheckMemory(const std::string& doing) {
  const double limit = MemoryLimitMb();
  const double rss = ResidentMemoryMb();
  if (rss <= limit) return;
  throw DataError(internal::Concat("out of memory: ", static_cast<long long>(rss), " MB in use ",
                                   doing, LimitHint("max_memory_mb", std::round(limit))));
}

}  // namespace hsm
