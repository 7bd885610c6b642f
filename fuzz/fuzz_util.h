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

// A file holding `data` (for readers that take a path), rewritten for every input; one per
// process, under $TMPDIR.
inline const std::string& InputFile(const uint8_t* data, size_t size, const char* suffix) {
  static const std::string path = [suffix] {
    const char* tmp = std::getenv("TMPDIR");
    return std::string(tmp && *tmp ? tmp : "/tmp") + "/hsm-fuzz-" + std::to_string(getpid()) +
           suffix;
  }();
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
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
    const char* tmp = std::getenv("TMPDIR");
    std::string d =
        std::string(tmp && *tmp ? tmp : "/tmp") + "/hsm-fuzz-" + std::to_string(getpid()) + ".d";
    mkdir(d.c_str(), 0700);
    return d;
  }();
  for (size_t i = 0; i < files.size() && i < parts.size(); ++i) {
    const std::string path = dir + "/" + files[i];
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    std::fwrite(parts[i].data(), 1, parts[i].size(), f);
    std::fclose(f);
  }
  return dir;
}

}  // namespace hsm::fuzz
