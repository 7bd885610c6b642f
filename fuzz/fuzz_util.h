#pragma once
// Shared by the libFuzzer targets (fuzz/*_fuzz.cc): hsm's readers must turn any bytes into a
// result or an hsm::Error (a clean error with its exit code); anything else (a crash, a
// sanitizer report, another exception) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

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

}  // namespace hsm::fuzz
