#pragma once
// Resource limits. An input beyond a limit is refused with an error that names the limit and the
// config key that raises it (the `limits:` section of any command's --config file), before the
// memory is taken, instead of the process being killed for running out of memory.
//
//   limits:
//     max_memory_mb: 8000        # resident memory of one hsm process; default 80 % of the
//                                # machine's memory, or of its cgroup's (a Slurm job's) limit
//     max_image_pixels: 268435456  # pixels of a map image (PGM, PNG); 2^28, 16384 x 16384
//     max_mesh_seconds: 0        # reading one mesh file; 0: 60 s + 10 s per MB of the file
#include <string>

namespace hsm {

class Config;

struct Limits {
  double max_memory_mb = 0;                // 0: DefaultMemoryLimitMb()
  long long max_image_pixels = 1LL << 28;  // map images
  double max_mesh_seconds = 0;             // 0: 60 s + 10 s per MB of the mesh file
  // Reads the `limits:` section of `c` (strict keys); ConfigError on a bad value.
  static Limits FromConfig(const Config& c);
};

// The limits in force (the defaults until SetLimits).
const Limits& CurrentLimits();
void SetLimits(const Limits& limits);
// 80 % of the smaller of the machine's physical memory and the cgroup v2 memory.max of this
// process, in MB.
double DefaultMemoryLimitMb();
// The memory limit in force, MB.
double MemoryLimitMb();
// The resident memory and the address space of a process (0: this one), MB, from
// /proc/<pid>/statm (0 when it cannot be read).
double ResidentMemoryMb(int pid = 0);
double AddressSpaceMb(int pid = 0);
// Throws DataError when the resident memory exceeds the limit; `doing` says what hsm was doing
// ("replaying out/log.jsonl: 10000 places") and goes into the message with the key that raises
// the limit.
void CheckMemory(const std::string& doing);
// " (limits.KEY = VALUE; raise it under limits: in the --config file)": the tail of the error of
// a limit that was hit.
std::string LimitHint(const std::string& key, double value);

}  // namespace hsm
