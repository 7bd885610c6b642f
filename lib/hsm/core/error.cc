#include "hsm/core/error.h"

namespace hsm {

std::string Where(const std::string& file, long line) {
  if (line > 0) return file + ":" + std::to_string(line) + ": ";
  return file + ": ";
}

}  // namespace hsm
