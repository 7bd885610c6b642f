#pragma once
// Helpers shared by the grid tests: the data folder and scratch files.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace hsm::grid::testing {

// $HSM_DATA, else ${HSM_SOURCE_DIR}/../shared/data.
inline std::string DataDir() {
  if (const char* d = std::getenv("HSM_DATA"); d && *d) return d;
  return std::string(HSM_SOURCE_DIR) + "/../shared/data";
}

// A scratch folder removed at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("hsm_grid_test_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  // Writes `content` to `name` in the folder; returns the full path.
  std::string Write(const std::string& name, const std::string& content) const {
    const std::string p = (path_ / name).string();
    std::ofstream out(p, std::ios::binary);
    out << content;
    return p;
  }
  std::string Path(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace hsm::grid::testing
