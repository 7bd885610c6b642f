#pragma once
// Helpers of the end-to-end tests: a scratch folder per test, running the hsm binary with its
// exit status, stdout and stderr captured, and small file utilities.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "hsm/core/json.h"

extern char** environ;

namespace hsm::e2e {

using Json = nlohmann::json;

// The 8-byte signature every PNG file starts with.
inline const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);

inline std::string SourceDir() { return HSM_SOURCE_DIR; }

// $HSM_DATA, default ${HSM_SOURCE_DIR}/../shared/data.
inline std::string DataDir() {
  if (const char* env = std::getenv("HSM_DATA"); env && *env) return env;
  return HSM_SOURCE_DIR "/../shared/data";
}

inline bool Exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void WriteFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

// The lines of a text file, without their '\n'.
inline std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Parses a JSON file; a parse error becomes a test failure and a null value.
inline Json ReadJson(const std::string& path) {
  Json j = Json::parse(ReadFile(path), nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << path << " is not valid JSON";
  return j;
}

inline bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// A fresh folder made by mkdtemp under /tmp, removed with its content on destruction.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/hsm-e2e-XXXXXX";
    const char* p = ::mkdtemp(tmpl);
    if (p == nullptr) {
      ADD_FAILURE() << "mkdtemp failed: " << std::strerror(errno);
      return;
    }
    path_ = p;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

struct RunResult {
  std::vector<std::string> args;
  int exit_code = -1;  // the process' exit status; 128 + signal when it was killed
  std::string out, err;
};

inline std::ostream& operator<<(std::ostream& os, const RunResult& r) {
  os << "command: hsm";
  for (const auto& a : r.args) os << " '" << a << "'";
  os << "\nexit code: " << r.exit_code << "\nstderr: " << r.err.substr(0, 2000)
     << "\nstdout: " << r.out.substr(0, 2000) << (r.out.size() > 2000 ? "..." : "");
  return os;
}

// Runs `binary` with `args` (no shell involved) and the environment plus `env` ("NAME=value"
// entries); stdout and stderr go to files in `scratch_dir`, which are read back and removed.
inline RunResult RunProgram(const std::string& binary, const std::vector<std::string>& args,
                            const std::string& scratch_dir,
                            const std::vector<std::string>& env = {}) {
  static int counter = 0;
  RunResult r;
  r.args = args;
  const std::string stem = scratch_dir + "/.hsm-run-" + std::to_string(counter++);
  const std::string out_path = stem + ".out", err_path = stem + ".err";
  std::vector<std::string> argv_s = {binary};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> env_s;
  for (char** e = environ; *e; ++e) env_s.push_back(*e);
  env_s.insert(env_s.end(), env.begin(), env.end());
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    ADD_FAILURE() << "cannot start " << binary << ": " << std::strerror(rc);
    return r;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status))
    r.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    r.exit_code = 128 + WTERMSIG(status);
  r.out = ReadFile(out_path);
  r.err = ReadFile(err_path);
  std::error_code ec;
  std::filesystem::remove(out_path, ec);
  std::filesystem::remove(err_path, ec);
  return r;
}

// Runs HSM_BINARY with `args` (RunProgram).
inline RunResult RunHsm(const std::vector<std::string>& args, const std::string& scratch_dir,
                        const std::vector<std::string>& env = {}) {
  return RunProgram(HSM_BINARY, args, scratch_dir, env);
}

// A test with its own scratch folder; P("x") is a path inside it.
class HsmTest : public ::testing::Test {
 protected:
  std::string P(const std::string& rel) const { return tmp_.path() + "/" + rel; }
  RunResult Hsm(const std::vector<std::string>& args,
                const std::vector<std::string>& env = {}) const {
    return RunHsm(args, tmp_.path(), env);
  }

  // hsm generate office into P(dir); a failure is fatal for the test.
  void Generate(const std::string& dir, int people = 2, int days = 7, int seed = 3) const {
    const RunResult r =
        Hsm({"generate", "office", "--people", std::to_string(people), "--days",
             std::to_string(days), "--seed", std::to_string(seed), "--out", P(dir), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r;
  }

  // A grid-mode replay of P(data)/observations.jsonl with configs/office-demo.yaml into P(out).
  void ReplayGrid(const std::string& data, const std::string& out,
                  const std::vector<std::string>& extra = {}) const {
    std::vector<std::string> args = {"map-replay",
                                     "--log",
                                     P(data + "/observations.jsonl"),
                                     "--map",
                                     P(data + "/office.yaml"),
                                     "--config",
                                     SourceDir() + "/configs/office-demo.yaml",
                                     "--out",
                                     P(out),
                                     "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = Hsm(args);
    ASSERT_EQ(r.exit_code, 0) << r;
  }

  TempDir tmp_;
};

}  // namespace hsm::e2e
