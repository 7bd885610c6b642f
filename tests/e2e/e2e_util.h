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
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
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

// A program started by SpawnProgram, to be waited for with WaitProgram.
struct Spawned {
  pid_t pid = -1;
  std::vector<std::string> args;
  std::string out_path, err_path;
};

// Starts `binary` with `args` (no shell involved) and the environment plus `env` ("NAME=value"
// entries); stdout and stderr go to files in `scratch_dir`. pid < 0 (and a test failure) when
// it cannot start.
inline Spawned SpawnProgram(const std::string& binary, const std::vector<std::string>& args,
                            const std::string& scratch_dir,
                            const std::vector<std::string>& env = {}) {
  static int counter = 0;
  Spawned s;
  s.args = args;
  const std::string stem = scratch_dir + "/.hsm-run-" + std::to_string(counter++);
  s.out_path = stem + ".out";
  s.err_path = stem + ".err";
  std::vector<std::string> argv_s = {binary};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, s.out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, s.err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> env_s;
  for (char** e = environ; *e; ++e) env_s.push_back(*e);
  env_s.insert(env_s.end(), env.begin(), env.end());
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  const int rc = posix_spawnp(&s.pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    ADD_FAILURE() << "cannot start " << binary << ": " << std::strerror(rc);
    s.pid = -1;
  }
  return s;
}

// Waits for a spawned program; its exit status, stdout and stderr (the files are removed).
inline RunResult WaitProgram(const Spawned& s) {
  RunResult r;
  r.args = s.args;
  if (s.pid < 0) return r;
  int status = 0;
  while (waitpid(s.pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status))
    r.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    r.exit_code = 128 + WTERMSIG(status);
  r.out = ReadFile(s.out_path);
  r.err = ReadFile(s.err_path);
  std::error_code ec;
  std::filesystem::remove(s.out_path, ec);
  std::filesystem::remove(s.err_path, ec);
  return r;
}

// Runs `binary` with `args` to its end (SpawnProgram, WaitProgram).
inline RunResult RunProgram(const std::string& binary, const std::vector<std::string>& args,
                            const std::string& scratch_dir,
                            const std::vector<std::string>& env = {}) {
  return WaitProgram(SpawnProgram(binary, args, scratch_dir, env));
}

// Every regular file below `dir` (relative path -> content), but those whose file name is in
// `skip`.
inline std::map<std::string, std::string> FolderFiles(const std::string& dir,
                                                      const std::set<std::string>& skip = {}) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  for (std::filesystem::recursive_directory_iterator it(dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    if (!it->is_regular_file() || skip.count(it->path().filename().string())) continue;
    files[std::filesystem::relative(it->path(), dir).string()] = ReadFile(it->path().string());
  }
  return files;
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

  // The arguments of a grid-mode replay of P(data)/observations.jsonl (a generated office) with
  // configs/office-demo.yaml into P(out).
  std::vector<std::string> GridReplayArgs(const std::string& data, const std::string& out) const {
    return {"map-replay",
            "--log",
            P(data + "/observations.jsonl"),
            "--map",
            P(data + "/office.yaml"),
            "--config",
            SourceDir() + "/configs/office-demo.yaml",
            "--out",
            P(out),
            "--quiet"};
  }

  // Runs that replay (GridReplayArgs) with `extra` arguments; a failure is fatal for the test.
  void ReplayGrid(const std::string& data, const std::string& out,
                  const std::vector<std::string>& extra = {}) const {
    std::vector<std::string> args = GridReplayArgs(data, out);
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = Hsm(args);
    ASSERT_EQ(r.exit_code, 0) << r;
  }

  // Runs hsm `args` (which write into the folder `out`) to its end; then, for each of
  // `fractions` (5 % to 65 %) of that run's wall time, from an empty `out`: starts it again, kills
  // it with SIGKILL at that moment, checks that every file it left under a final name is complete
  // (equal to the uninterrupted run's), and re-runs it, which must give byte-identical outputs with
  // no temporary or lock file left. Files named in `volatile_files` (timings) are not compared.
  void ExpectKilledRunsRerunIdentically(const std::vector<std::string>& args,
                                        const std::string& out,
                                        const std::set<std::string>& volatile_files,
                                        const std::vector<double>& fractions = {0.05, 0.2, 0.35,
                                                                                0.5, 0.65}) const {
    auto clean = [&] {
      std::error_code ec;
      std::filesystem::remove_all(out, ec);
    };
    clean();
    const auto t0 = std::chrono::steady_clock::now();
    const RunResult ref = Hsm(args);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(ref.exit_code, 0) << ref;
    const std::map<std::string, std::string> want = FolderFiles(out, volatile_files);
    ASSERT_FALSE(want.empty());
    int killed = 0;
    for (double f : fractions) {
      clean();
      const Spawned s = SpawnProgram(HSM_BINARY, args, tmp_.path());
      ASSERT_GE(s.pid, 0);
      std::this_thread::sleep_for(std::chrono::duration<double>(f * wall));
      ::kill(s.pid, SIGKILL);
      const RunResult k = WaitProgram(s);
      if (k.exit_code == 128 + SIGKILL) ++killed;
      for (const auto& [name, content] : FolderFiles(out, volatile_files)) {
        const std::string file = std::filesystem::path(name).filename().string();
        if (file == ".hsm.lock" || file.find(".tmp.") != std::string::npos) continue;
        auto it = want.find(name);
        ASSERT_TRUE(it != want.end()) << name << " after a kill at " << f << " of the run";
        EXPECT_TRUE(it->second == content) << name << " is incomplete after a kill at " << f;
      }
      const RunResult again = Hsm(args);
      ASSERT_EQ(again.exit_code, 0) << again;
      const std::map<std::string, std::string> got = FolderFiles(out, volatile_files);
      EXPECT_EQ(got.size(), want.size()) << "files differ after a kill at " << f;
      for (const auto& [name, content] : want) {
        auto it = got.find(name);
        EXPECT_TRUE(it != got.end() && it->second == content)
            << name << " differs from the uninterrupted run's after a kill at " << f;
      }
    }
    // The kills must have hit running processes (else the test proved nothing); the last
    // moments may miss on a machine whose load changed since the timed run.
    EXPECT_GE(killed, 2) << "only " << killed << " of " << fractions.size()
                         << " kills hit a running process";
  }

  TempDir tmp_;
};

}  // namespace hsm::e2e
