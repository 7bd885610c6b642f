// End-to-end tests of hsm under faults: two runs into one output folder, a full disk (a file-size
// limit, and a small tmpfs where the test may mount one), and runs killed with SIGKILL at
// several moments, whose re-runs must give byte-identical outputs.
#include <sys/mount.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "e2e/e2e_util.h"

namespace hsm::e2e {
namespace {

class Faults : public HsmTest {
 protected:
  // Names of AtomicFileWriter temporaries and lock files below `dir`.
  std::vector<std::string> Leftovers(const std::string& dir) const {
    std::vector<std::string> v;
    for (const auto& [name, content] : FolderFiles(dir))
      if (name.find(".tmp.") != std::string::npos || name.find(".hsm.lock") != std::string::npos)
        v.push_back(name);
    return v;
  }
};

// Waits up to 60 s for `path` to exist; false when it never does.
bool WaitForFile(const std::string& path) {
  for (int i = 0; i < 600 && !Exists(path); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  return Exists(path);
}

TEST_F(Faults, AFolderHeldByAnotherProcessIsRefusedNamingTheHolder) {
  // A holder that is not hsm (util-linux' flock): the refusal does not depend on timing.
  Generate("d");
  std::filesystem::create_directories(P("out"));
  WriteFile(P("out/.hsm.lock"), "pid 4242, a test's holder, since now\n");
  const Spawned holder = SpawnProgram(
      "flock", {"--exclusive", "--close", P("out/.hsm.lock"), "sleep", "20"}, tmp_.path());
  ASSERT_GE(holder.pid, 0);
  // flock(1) holds the lock once `flock --nonblock` on the same file fails.
  bool held = false;
  for (int i = 0; i < 100 && !held; ++i) {
    held =
        RunProgram("flock", {"--nonblock", P("out/.hsm.lock"), "true"}, tmp_.path()).exit_code != 0;
    if (!held) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(held) << "flock(1) did not take the lock";
  const RunResult r = Hsm(GridReplayArgs("d", "out"));
  ::kill(holder.pid, SIGKILL);
  WaitProgram(holder);
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("in use by another run (pid 4242, a test's holder"), std::string::npos) << r;
  EXPECT_NE(r.err.find("choose another --out"), std::string::npos) << r;
  EXPECT_FALSE(Exists(P("out/maps.json")));
  // The holder gone (killed), the folder is free again.
  const RunResult again = Hsm(GridReplayArgs("d", "out"));
  EXPECT_EQ(again.exit_code, 0) << again;
  EXPECT_TRUE(Exists(P("out/maps.json")));
  EXPECT_TRUE(Leftovers(P("out")).empty());
}

TEST_F(Faults, TwoHsmRunsIntoOneFolderTheSecondRefusesWhileTheFirstWrites) {
  Generate("d", 4, 28);
  const Spawned first = SpawnProgram(HSM_BINARY, GridReplayArgs("d", "out"), tmp_.path());
  ASSERT_TRUE(WaitForFile(P("out/.hsm.lock")));
  const RunResult second =
      Hsm({"simulate", "--world", SourceDir() + "/configs/worlds/thesis-4.3/world.yaml", "--days",
           "1", "--out", P("out"), "--quiet"});
  int status = 0;
  const bool first_still_running = waitpid(first.pid, &status, WNOHANG) == 0;
  const RunResult r1 = first_still_running ? WaitProgram(first) : RunResult{};
  ASSERT_TRUE(first_still_running) << "the first run ended before the second: make it longer";
  EXPECT_EQ(r1.exit_code, 0) << r1;
  EXPECT_EQ(second.exit_code, 1) << second;
  EXPECT_NE(second.err.find("in use by another run (pid " + std::to_string(first.pid) +
                            ", hsm map-replay"),
            std::string::npos)
      << second;
  EXPECT_FALSE(Exists(P("out/summary.json")));  // the second wrote nothing
  EXPECT_TRUE(Exists(P("out/maps.json")));
  EXPECT_TRUE(Leftovers(P("out")).empty());
}

TEST_F(Faults, AFileSizeLimitIsAClearErrorAndThePreviousOutputsStayIntact) {
  Generate("d");
  ASSERT_EQ(Hsm(GridReplayArgs("d", "out")).exit_code, 0);
  const auto before = FolderFiles(P("out"));
  const auto maps_size = before.at("maps.json").size();
  ASSERT_GT(maps_size, 100000u);
  // ulimit -f: a limit below the maps file's size (prlimit(1) sets it for the one command).
  const std::string limit = "--fsize=" + std::to_string(maps_size / 2);
  std::vector<std::string> args = {limit, HSM_BINARY};
  for (const auto& a : GridReplayArgs("d", "out")) args.push_back(a);
  const RunResult r = RunProgram("prlimit", args, tmp_.path());
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("maps.json: write failed: File too large"), std::string::npos) << r;
  EXPECT_EQ(FolderFiles(P("out")), before) << "the previous outputs changed";
  // Into a new folder: no partial file under a final name, and no folder left behind.
  args = {limit, HSM_BINARY};
  for (const auto& a : GridReplayArgs("d", "new")) args.push_back(a);
  const RunResult n = RunProgram("prlimit", args, tmp_.path());
  EXPECT_EQ(n.exit_code, 1) << n;
  EXPECT_FALSE(Exists(P("new"))) << "a failed run into a new folder left it behind";
}

TEST_F(Faults, AFullFileSystemIsAClearErrorAndThePreviousOutputsStayIntact) {
  Generate("d");
  ASSERT_EQ(Hsm(GridReplayArgs("d", "probe")).exit_code, 0);
  size_t total = 0;
  for (const auto& [name, content] : FolderFiles(P("probe"))) total += content.size();
  const size_t maps = FolderFiles(P("probe")).at("maps.json").size();
  // Room for one set of outputs but not for a second maps file beside the first (a rewrite
  // needs both until the new one replaces the old).
  const size_t size = ((total + maps / 2) / 4096 + 4) * 4096;
  std::filesystem::create_directories(P("disk"));
  const std::string opts = "size=" + std::to_string(size);
  if (::mount("tmpfs", P("disk").c_str(), "tmpfs", 0, opts.c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(errno)
                 << "): the file-size-limit test covers the same writes";
  const RunResult first = Hsm(GridReplayArgs("d", "disk/out"));
  const auto before = FolderFiles(P("disk/out"));
  const RunResult second = Hsm(GridReplayArgs("d", "disk/out"));
  const auto after = FolderFiles(P("disk/out"));
  const auto leftovers = Leftovers(P("disk/out"));
  ::umount2(P("disk").c_str(), MNT_DETACH);
  EXPECT_EQ(first.exit_code, 0) << first;
  EXPECT_EQ(second.exit_code, 1) << second;
  EXPECT_NE(second.err.find("No space left on device"), std::string::npos) << second;
  EXPECT_EQ(after, before) << "the previous outputs changed";
  EXPECT_TRUE(leftovers.empty());
}

TEST_F(Faults, MapsBeyondTheMemoryLimitAreAClearErrorNamingTheKey) {
  // 3000 places, each observed: some 80 MB of maps, over a 40 MB limit.
  std::string log =
      "{\"format\":\"hsm.observations\",\"version\":1,\"labels\":[\"concentrating\","
      "\"tired\",\"relaxed\",\"napping\",\"social\",\"neutral\"]}\n";
  for (int i = 0; i < 9000; ++i)
    log += "{\"t\":" + std::to_string(i * 10) + ",\"place\":\"p" + std::to_string(i % 3000) +
           "\",\"evidence\":[{\"source\":\"S\",\"dist\":[0.5,0.1,0.1,0.1,0.1,0.1]}]}\n";
  WriteFile(P("many.jsonl"), log);
  WriteFile(P("limits.yaml"), "limits:\n  max_memory_mb: 40\n");
  const RunResult r = Hsm({"map-replay", "--log", P("many.jsonl"), "--config", P("limits.yaml"),
                           "--out", P("out"), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("out of memory"), std::string::npos) << r;
  EXPECT_NE(r.err.find("limits.max_memory_mb = 40; raise it under limits:"), std::string::npos)
      << r;
  EXPECT_FALSE(Exists(P("out")));  // nothing half-written
  // The default limit (a share of this machine's memory) lets it through.
  EXPECT_EQ(Hsm({"map-replay", "--log", P("many.jsonl"), "--out", P("out"), "--quiet"}).exit_code,
            0);
}

TEST_F(Faults, AKilledResumedReplayRerunsToIdenticalOutputs) {
  Generate("d", 2, 9);
  // The first week's records, then a resumed replay of the two days after it.
  std::string first, second;
  for (const auto& line : ReadLines(P("d/observations.jsonl"))) {
    if (line.empty()) continue;
    const Json j = Json::parse(line);
    if (!j.contains("t")) {  // the header, in both
      first += line + "\n";
      second += line + "\n";
    } else {
      (j["t"].get<double>() < 7 * 86400.0 ? first : second) += line + "\n";
    }
  }
  ASSERT_FALSE(first.empty());
  ASSERT_FALSE(second.empty());
  WriteFile(P("d/week1.jsonl"), first);
  WriteFile(P("d/week2.jsonl"), second);
  std::vector<std::string> args = GridReplayArgs("d", "w1");
  args[2] = P("d/week1.jsonl");
  ASSERT_EQ(Hsm(args).exit_code, 0);
  args = GridReplayArgs("d", "w2");
  args[2] = P("d/week2.jsonl");
  args.erase(args.begin() + 5, args.begin() + 7);  // the options come from the map
  args.insert(args.end(), {"--resume", P("w1/maps.json"), "--snapshot-every", "1200"});
  ExpectKilledRunsRerunIdentically(args, P("w2"), {});
}

TEST_F(Faults, AKilledSimulationRerunsToIdenticalOutputs) {
  const std::string world = SourceDir() + "/configs/worlds/thesis-4.3";
  ExpectKilledRunsRerunIdentically(
      {"simulate", "--world", world + "/world.yaml", "--config", world + "/simulate.yaml", "--days",
       "2", "--threads", "2", "--out", P("sim"), "--quiet"},
      P("sim"), {"timing.json"});
}

}  // namespace
}  // namespace hsm::e2e
