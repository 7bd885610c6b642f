// The Snakemake workflow (workflow/Snakefile, docs/workflow.md) on a small manifest: every kind
// of set it runs without real data (a generated office, a recorded timeline, a simulated world)
// goes through its stages into the report; the stages' outputs are those of the hsm commands
// run by hand; a re-run does nothing, and a changed parameter redoes only the jobs that depend
// on it; the shipped Slurm profile, on a one-node Slurm started for the test, gives the same
// outputs; the dashboard loads in a headless browser. Needs Debian's snakemake, slurm-wlm, munge
// and chromium (scripts/setup.sh installs them).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "e2e/e2e_util.h"

namespace hsm::e2e {
namespace workflow_test {

bool HaveSnakemake() { return std::system("snakemake --version > /dev/null 2>&1") == 0; }

class Workflow : public HsmTest {
 protected:
  void SetUp() override {
    HsmTest::SetUp();
    if (!HaveSnakemake()) GTEST_SKIP() << "no snakemake on PATH (scripts/setup.sh installs it)";
  }
  RunResult Snakemake(const std::string& manifest, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"--snakefile",  SourceDir() + "/workflow/Snakefile",
                                     "--configfile", manifest,
                                     "--cores",      "2",
                                     "--directory",  P("")};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunProgram("snakemake", args, P(""));
  }
  // `out` is the output folder as the manifest names it (relative: below the working folder).
  // With `benchmark`, a speed-up of a benchmark program too (its timings differ between runs).
  void WriteManifest(const std::string& path, int world_days, const std::string& out = "",
                     bool benchmark = false) {
    std::ofstream f(path);
    f << "hsm: " << HSM_BINARY << "\nout: " << (out.empty() ? P("out") : out) << "\nthreads: 2\n"
      << "offices:\n  - {name: small, people: 2, days: 7, seed: 3, classifiers: [0.8]}\n"
      << "timelines:\n  - {name: p1, path: " << P("recorded/timelines/p1")
      << ", classifiers: [0.2, matrix], anomaly_test_days: 2, presence: false}\n"
      << "worlds:\n  - {name: drawn, world: configs/worlds/drawn-office/world.yaml, days: "
      << world_days << "}\n";
    if (benchmark)
      f << "benchmarks:\n  - {name: cover, program: line_cover_bench, baseline: "
        << "BM_NaiveExact/layout:0/n:8, benchmark: BM_MinLineCover/layout:0/n:8, "
        << "repetitions: 1}\n";
  }
};

TEST_F(Workflow, RunsTheManifestAndRedoesOnlyWhatChanged) {
  // A "recorded" timeline: one of a generated office's, read as a data set of its own.
  ASSERT_EQ(Hsm({"generate", "office", "--people", "2", "--days", "9", "--seed", "5", "--quiet",
                 "--out", P("recorded")})
                .exit_code,
            0);
  const std::string manifest = P("manifest.yaml");
  WriteManifest(manifest, 1, "", /*benchmark=*/true);
  const RunResult r = Snakemake(manifest, {"-q"});
  ASSERT_EQ(r.exit_code, 0) << r;

  const Json figures = ReadJson(P("out/report/figures.json"));
  EXPECT_EQ(figures["format"], "hsm.figures");
  for (const char* name :
       {"offices/small/pooled accuracy, classifier 0.8, auto", "offices/small/replay accuracy",
        "timelines/p1/pooled accuracy, classifier matrix, auto",
        "timelines/p1/replay mean log-loss", "timelines/p1/context ROC AUC",
        "worlds/drawn/no-history ratio to oracle"}) {
    ASSERT_TRUE(figures["figures"].contains(name)) << name << "\n" << figures.dump(1);
    const double v = figures["figures"][name].get<double>();
    EXPECT_TRUE(v >= 0 && v <= 1.5) << name << " = " << v;
  }
  // The speed-up of the exact line cover over the naive search, both timed in this run.
  const std::string speed_up =
      "benchmarks/cover/BM_MinLineCover/layout:0/n:8 over BM_NaiveExact/layout:0/n:8 speed-up";
  ASSERT_TRUE(figures["figures"].contains(speed_up)) << figures.dump(1);
  EXPECT_GT(figures["figures"][speed_up].get<double>(), 1.0);
  // The dashboard: every figure in a table with its trend, each set's pictures beside it.
  const std::string md = ReadFile(P("out/report/report.md"));
  EXPECT_NE(md.find("### eval (timeline-report.json"), std::string::npos) << md;
  EXPECT_NE(md.find("![offices/small/grid/maps.png](../offices/small/grid/maps.png)"),
            std::string::npos)
      << md;
  const std::string page = ReadFile(P("out/report/index.html"));
  for (const char* part : {"<h2 id=\"timelines-p1\">timelines/p1</h2>", "<svg class=\"trend\"",
                           "src=\"../offices/small/grid/maps.png\"",
                           "src=\"../worlds/drawn/simulate/snapshots/", "replay mean log-loss"})
    EXPECT_NE(page.find(part), std::string::npos) << part;

  // A stage's outputs are those of its hsm command run by hand.
  ASSERT_EQ(Hsm({"eval", "timeline", P("recorded/timelines/p1"), "--classifiers", "0.2,matrix",
                 "--threads", "2", "--quiet", "--out", P("by-hand")})
                .exit_code,
            0);
  EXPECT_EQ(ReadFile(P("out/timelines/p1/eval/timeline-report.json")),
            ReadFile(P("by-hand/timeline-report.json")));

  // Nothing to redo; then a world's days changed: its simulation and the report only.
  const RunResult again = Snakemake(manifest, {"-n"});
  ASSERT_EQ(again.exit_code, 0) << again;
  EXPECT_NE((again.out + again.err).find("Nothing to be done"), std::string::npos) << again;
  WriteManifest(manifest, 2);
  const RunResult changed = Snakemake(manifest, {"-n", "-q"});
  ASSERT_EQ(changed.exit_code, 0) << changed;
  const std::string jobs = changed.out + changed.err;
  EXPECT_NE(jobs.find("simulate_world"), std::string::npos) << jobs;
  EXPECT_NE(jobs.find("report"), std::string::npos) << jobs;
  for (const char* untouched : {"generate_office", "eval_office", "eval_timeline", "replay_"})
    EXPECT_EQ(jobs.find(untouched), std::string::npos) << untouched << "\n" << jobs;
}

// A one-node Slurm cluster on this machine, in a scratch folder: munged, slurmctld and slurmd
// with a config of their own (no accounting database), stopped at the end. `why_not` says why
// it could not start (not root, a program missing, the node never idle).
class OneNodeSlurm {
 public:
  explicit OneNodeSlurm(const std::string& dir) : dir_(dir) {
    if (::geteuid() != 0) {
      why_not_ = "the daemons must run as root";
      return;
    }
    for (const char* program : {"munged", "slurmctld", "slurmd", "sbatch", "sinfo"}) {
      if (std::system(("command -v " + std::string(program) + " > /dev/null 2>&1").c_str()) != 0) {
        why_not_ = std::string(program) + " is not installed (apt install slurm-wlm munge)";
        return;
      }
    }
    std::filesystem::create_directories(dir_ + "/state");
    std::filesystem::create_directories(dir_ + "/spool");
    {
      std::ofstream key(dir_ + "/munge.key", std::ios::binary);
      std::ifstream random("/dev/urandom", std::ios::binary);
      std::string bytes(1024, '\0');
      random.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      key << bytes;
    }
    std::filesystem::permissions(dir_ + "/munge.key", std::filesystem::perms::owner_read);
    long mem_kb = 0;
    {
      std::ifstream meminfo("/proc/meminfo");
      std::string name;
      meminfo >> name >> mem_kb;  // MemTotal
    }
    const int port = 20000 + static_cast<int>(::getpid() % 20000) * 2;
    std::ofstream(conf()) << "ClusterName=hsmtest\nSlurmctldHost=localhost\nSlurmUser=root\n"
                          << "SlurmdUser=root\nAuthType=auth/munge\nCredType=cred/munge\n"
                          << "AuthInfo=socket=" << dir_ << "/munge.socket\n"
                          << "StateSaveLocation=" << dir_ << "/state\n"
                          << "SlurmdSpoolDir=" << dir_ << "/spool\n"
                          << "SlurmctldPidFile=" << dir_ << "/slurmctld.pid\n"
                          << "SlurmdPidFile=" << dir_ << "/slurmd.pid\n"
                          << "SlurmctldLogFile=" << dir_ << "/slurmctld.log\n"
                          << "SlurmdLogFile=" << dir_ << "/slurmd.log\n"
                          << "SlurmctldPort=" << port << "\nSlurmdPort=" << port + 1 << "\n"
                          << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
                          << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core_Memory\n"
                          << "JobAcctGatherType=jobacct_gather/none\n"
                          << "AccountingStorageType=accounting_storage/none\nMpiDefault=none\n"
                          << "ReturnToService=2\nNodeName=localhost CPUs="
                          << std::thread::hardware_concurrency()
                          << " RealMemory=" << mem_kb / 1024 * 9 / 10 << " State=UNKNOWN\n"
                          << "PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE "
                          << "State=UP\n";
    const std::vector<std::vector<std::string>> daemons = {
        {"munged", "--key-file=" + dir_ + "/munge.key", "--socket=" + dir_ + "/munge.socket",
         "--pid-file=" + dir_ + "/munged.pid", "--log-file=" + dir_ + "/munged.log",
         "--seed-file=" + dir_ + "/munge.seed", "-f"},
        {"slurmctld", "-c", "-i"},
        {"slurmd", "-N", "localhost"}};
    for (const auto& d : daemons) {
      const RunResult r = RunProgram(d[0], {d.begin() + 1, d.end()}, dir_, env());
      if (r.exit_code != 0) {
        why_not_ = d[0] + " did not start: " + r.err;
        return;
      }
    }
    for (int i = 0; i < 60; ++i) {  // the node idle within 30 s
      const RunResult r = RunProgram("sinfo", {"-h", "-o", "%t"}, dir_, env());
      if (r.out.rfind("idle", 0) == 0) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    why_not_ = "the node did not become idle in 30 s (" + dir_ + "/slurmd.log)";
  }
  ~OneNodeSlurm() {  // stopped in turn, each waited for (up to 10 s) before the next
    for (const char* pid_file : {"slurmd.pid", "slurmctld.pid", "munged.pid"}) {
      std::ifstream f(dir_ + "/" + pid_file);
      pid_t pid = 0;
      if (!(f >> pid) || pid <= 0 || ::kill(pid, SIGTERM) != 0) continue;
      for (int i = 0; i < 100 && ::kill(pid, 0) == 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  const std::string& why_not() const { return why_not_; }
  std::vector<std::string> env() const { return {"SLURM_CONF=" + conf()}; }

 private:
  std::string conf() const { return dir_ + "/slurm.conf"; }
  std::string dir_, why_not_;
};

// The small manifest through the shipped Slurm profile gives the local run's outputs, byte for
// byte (timings aside); where a one-node Slurm cannot start here, the test says why and skips.
TEST_F(Workflow, TheSlurmProfileGivesTheLocalRunsOutputs) {
  const OneNodeSlurm slurm(P("slurm"));
  if (!slurm.why_not().empty()) GTEST_SKIP() << "no one-node Slurm here: " << slurm.why_not();
  ASSERT_EQ(Hsm({"generate", "office", "--people", "2", "--days", "9", "--seed", "5", "--quiet",
                 "--out", P("recorded")})
                .exit_code,
            0);
  std::map<std::string, std::map<std::string, std::string>> outputs;
  for (const std::string run : {"local", "cluster"}) {
    std::filesystem::create_directories(P(run));
    WriteManifest(P(run + "/manifest.yaml"), 1, "out");  // no benchmark: its times differ
    std::vector<std::string> args = {"--snakefile",
                                     SourceDir() + "/workflow/Snakefile",
                                     "--configfile",
                                     P(run + "/manifest.yaml"),
                                     "--directory",
                                     P(run),
                                     "-q"};
    if (run == "local") {
      args.insert(args.end(), {"--cores", "2"});
    } else {
      args.insert(args.end(), {"--profile", SourceDir() + "/workflow/profiles/slurm"});
    }
    const RunResult r = RunProgram("snakemake", args, P(""), slurm.env());
    ASSERT_EQ(r.exit_code, 0) << r;
    // Wall times, and the report pages that say when they were written, differ.
    outputs[run] = FolderFiles(P(run + "/out"), {"timing.json", "index.html", "report.md"});
  }
  EXPECT_GE(outputs["local"].size(), 20u);
  EXPECT_EQ(outputs["local"], outputs["cluster"]);
  EXPECT_TRUE(std::filesystem::is_directory(P("cluster/slurm-logs")));
}

// scripts/nightly.sh: exit 0 while every figure holds against the baselines blessed from a run,
// 3 naming the figure once a parameter is made worse (the simulated robot's entropy threshold,
// which keeps it passive), and a history line per night.
TEST_F(Workflow, NightlyExitsThreeNamingTheFigureAWorseParameterRegresses) {
  const std::string config = P("simulate.yaml"), manifest = P("nightly.yaml");
  const std::string good = ReadFile(SourceDir() + "/configs/simulate-large-office.yaml");
  std::ofstream(config) << good;
  std::ofstream(manifest) << "hsm: " << HSM_BINARY << "\nout: " << P("out") << "\n"
                          << "worlds:\n  - {name: drawn, world: "
                          << "configs/worlds/drawn-office/world.yaml, config: " << config
                          << ", days: 1}\n";
  const std::string nightly = SourceDir() + "/scripts/nightly.sh";
  const RunResult first = RunProgram("bash", {nightly, manifest}, P(""));
  ASSERT_EQ(first.exit_code, 0) << first;
  EXPECT_NE(first.out.find("no baselines"), std::string::npos) << first;
  const RunResult bless =
      Hsm({"eval", "compare", P("out"), P("out"), "--bless", P("baselines.yaml")});
  ASSERT_EQ(bless.exit_code, 0) << bless;
  std::ofstream(manifest, std::ios::app) << "baselines: " << P("baselines.yaml") << "\n";
  const RunResult holds = RunProgram("bash", {nightly, manifest}, P(""));
  EXPECT_EQ(holds.exit_code, 0) << holds;
  EXPECT_NE(holds.out.find("3 compared, 0 regressed"), std::string::npos) << holds;

  std::string worse = good;
  worse.replace(worse.find("entropy_threshold: 1.7"), 22, "entropy_threshold: 0.01");
  std::ofstream(config) << worse;
  const RunResult regressed = RunProgram("bash", {nightly, manifest}, P(""));
  EXPECT_EQ(regressed.exit_code, 3) << regressed;
  EXPECT_NE(regressed.out.find("regressed: worlds/drawn/hsm ratio to oracle"), std::string::npos)
      << regressed;
  EXPECT_EQ(ReadLines(P("out/history.jsonl")).size(), 3u);
  const Json figures = ReadJson(P("out/report/figures.json"));
  EXPECT_EQ(figures["baselines"]["regressed"], Json::array({"worlds/drawn/hsm ratio to oracle"}));
  EXPECT_NE(ReadFile(P("out/report/report.md")).find("| regressed |"), std::string::npos);
  EXPECT_NE(ReadFile(P("out/report/index.html")).find("<tr class=\"regressed\">"),
            std::string::npos);

  // The same judgement by hand: the baselines against the worsened run.
  const RunResult compare = Hsm({"eval", "compare", P("baselines.yaml"), P("out")});
  EXPECT_EQ(compare.exit_code, 3) << compare;
  EXPECT_NE(compare.out.find("| worlds/drawn/hsm ratio to oracle |"), std::string::npos) << compare;
  EXPECT_NE(compare.out.find("1 regressed"), std::string::npos) << compare;
}

bool HaveChromium() { return std::system("command -v chromium > /dev/null 2>&1") == 0; }

// The dashboard in a real (headless) browser: no console error, no picture it names missing,
// and a screenshot written beside it; a page with a broken picture and a console.error fails
// the same check.
TEST_F(Workflow, TheDashboardLoadsInAHeadlessBrowserWithoutAConsoleError) {
  if (!HaveChromium()) GTEST_SKIP() << "no chromium on PATH (scripts/setup.sh installs it)";
  const std::string manifest = P("manifest.yaml");
  std::ofstream(manifest)
      << "hsm: " << HSM_BINARY << "\nout: " << P("out") << "\n"
      << "offices:\n  - {name: small, people: 2, days: 3, classifiers: [0.8]}\n";
  const RunResult r = Snakemake(manifest, {"-q"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::string check = SourceDir() + "/scripts/check_dashboard.py";
  const RunResult ok = RunProgram("python3", {check, P("out/report/index.html")}, P(""));
  EXPECT_EQ(ok.exit_code, 0) << ok;
  EXPECT_NE(ok.out.find("0 console errors"), std::string::npos) << ok;
  ASSERT_TRUE(std::filesystem::exists(P("out/report/index.png")));
  EXPECT_EQ(ReadFile(P("out/report/index.png")).substr(1, 3), "PNG");

  std::ofstream(P("broken.html"))
      << "<!doctype html><html><head><meta charset=\"utf-8\"><title>x</title></head><body>"
      << "<img src=\"gone.png\"><script>console.error('drawn wrong')</script></body></html>";
  const RunResult bad = RunProgram("python3", {check, P("broken.html")}, P(""));
  EXPECT_EQ(bad.exit_code, 1) << bad;
  EXPECT_NE(bad.out.find("console.error: drawn wrong"), std::string::npos) << bad;
  EXPECT_NE(bad.out.find("gone.png"), std::string::npos) << bad;
}

TEST_F(Workflow, ABadManifestIsRefusedNamingTheEntry) {
  const std::string manifest = P("bad.yaml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"timelines:\n  - {name: aruba, path: x, clasifiers: [0.2]}\n",
       "timelines[0]: unknown key(s) ['clasifiers']"},
      {"skeletons:\n  - {name: k, path: skeletons/kard}\n",
       "skeletons[0]: missing ['format', 'mapping']"},
      {"worlds:\n  - {name: a/b, world: w.yaml}\n", "worlds[0]: name 'a/b' has a '/'"},
      {"renders:\n  - {name: k, skeletons: skeletons/kard}\n",
       "renders[0]: missing ['format', 'mapping', 'sequences']"},
      {"benchmarks:\n  - {name: b, program: mapping_bench, baseline: BM_A}\n",
       "benchmarks[0]: missing ['benchmark']"},
      {"lab: x\n", "unknown key 'lab'"}};
  for (const auto& [text, message] : cases) {
    std::ofstream(manifest) << "out: " << P("out") << "\n" << text;
    const RunResult r = Snakemake(manifest, {"-n"});
    EXPECT_NE(r.exit_code, 0) << r;
    EXPECT_NE((r.out + r.err).find(message), std::string::npos) << message << "\n" << r;
  }
}

}  // namespace workflow_test
}  // namespace hsm::e2e
