#pragma once
// Shared by the libFuzzer targets (fuzz/*_fuzz.cc): hsm's readers must turn any bytes into a
// result or an hsm::Error (a clean error with its exit code); anything else (a crash, a
// sanitizer report, another exception) is a finding.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hsm/core/error.h"

namespace hsm::fuzz {

// Runs fn(); hsm::Error is the expected way to refuse bad input.
template <typename F>
void Expect(F&& fn) {
  try {
    fn();
  } catch (const Error&) {
  }
}

// "$TMPDIR/hsm-fuzz-<pid><suffix>": one scratch name per process and suffix.
inline std::string ScratchPath(const char* suffix) {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp && *tmp ? tmp : "/tmp") + "/hsm-fuzz-" + std::to_string(getpid()) + suffix;
}

// Writes size bytes to path (abort on failure: a fuzzing set-up problem, not a finding).
inline void WriteBytes(const std::string& path, const void* data, size_t size) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
}

// A file holding `data` (for readers that take a path), rewritten for every input; one per
// process, under $TMPDIR.
inline const std::string& InputFile(const uint8_t* data, size_t size, const char* suffix) {
  static const std::string path = ScratchPath(suffix);
  WriteBytes(path, data, size);
  return path;
}

// The input cut at NUL bytes into `n` parts (missing parts are empty; NULs beyond the n - 1st
// stay in the last part), for readers that take a folder of several files.
inline std::vector<std::string> Parts(const uint8_t* data, size_t size, size_t n) {
  std::vector<std::string> parts(n);
  size_t p = 0;
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == 0 && p + 1 < n) {
      ++p;
      continue;
    }
    parts[p] += static_cast<char>(data[i]);
  }
  return parts;
}

// A folder (one per process, under $TMPDIR) holding files[i] = parts[i], rewritten for every
// input (a missing part is an empty file).
inline const std::string& InputDir(const std::vector<std::string>& parts,
                                   const std::vector<std::string>& files) {
  static const std::string dir = [] {
    std::string d = ScratchPath(".d");
    mkdir(d.c_str(), 0700);
    return d;
  }();
  for (size_t i = 0; i < files.size() && i < parts.size(); ++i)
    WriteBytes(dir + "/" + files[i], parts[i].data(), parts[i].size());
  return dir;
}

}  // namespace hsm::fuzz
