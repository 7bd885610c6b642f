#pragma once
// Helpers shared by every test folder: a scratch folder, exception checks, the data folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace hsm::testing {

// A fresh folder under the system temporary folder, removed with its content on destruction.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "hsm-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    if (info) name += std::string("-") + info->name();
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string path() const { return path_.string(); }
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  // Writes `content` to `name` in the folder; returns its path.
  std::string Write(const std::string& name, const std::string& content) const {
    const std::string p = File(name);
    std::ofstream out(p, std::ios::binary);
    out << content;
    return p;
  }
  // Names of the folder's entries, sorted.
  std::vector<std::string> List() const {
    std::vector<std::string> v;
    for (const auto& e : std::filesystem::directory_iterator(path_))
      v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }

 private:
  std::filesystem::path path_;
};

// Success when fn() throws an E whose message contains every string of `parts`.
template <typename E, typename F>
::testing::AssertionResult ThrowsWith(F&& fn, const std::vector<std::string>& parts) {
  try {
    fn();
  } catch (const E& e) {
    const std::string msg = e.what();
    for (const auto& p : parts)
      if (msg.find(p) == std::string::npos)
        return ::testing::AssertionFailure() << "message \"" << msg << "\" lacks \"" << p << "\"";
    return ::testing::AssertionSuccess() << msg;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "wrong exception type: " << e.what();
  }
  return ::testing::AssertionFailure() << "no exception thrown";
}

inline constexpr double kPi = std::numbers::pi;

// Element-wise EXPECT_NEAR of two vectors of the same size.
inline void ExpectNear(const std::vector<double>& got, const std::vector<double>& want,
                       double tol = 1e-12) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "entry " << i;
}

// $HSM_DATA, default ${HSM_SOURCE_DIR}/../shared/data.
inline std::string DataDir() {
  if (const char* env = std::getenv("HSM_DATA"); env && *env) return env;
  return HSM_SOURCE_DIR "/../shared/data";
}

}  // namespace hsm::testing
