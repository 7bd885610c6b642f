// The Snakemake workflow (workflow/Snakefile, docs/workflow.md) on a small manifest: every kind
// of set it runs without real data (a generated office, a recorded timeline, a simulated world)
// goes through its stages into the report; the stages' outputs are those of the hsm commands
// run by hand; a re-run does nothing, and a changed parameter redoes only the jobs that depend
// on it. Needs Debian's snakemake (scripts/setup.sh installs it).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "e2e/e2e_util.h"

namespace hsm::e2e {
namespace workflow_test {

bool HaveSnakemake() { return std::system("snakemake --version > /dev/null 2>&1") == 0; }

class Workflow : public HsmTest {
 protected:
  RunResult Snakemake(const std::string& manifest, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"--snakefile",  SourceDir() + "/workflow/Snakefile",
                                     "--configfile", manifest,
                                     "--cores",      "2",
                                     "--directory",  P("")};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunProgram("snakemake", args, P(""));
  }
  void WriteManifest(const std::string& path, int world_days) {
    std::ofstream f(path);
    f << "hsm: " << HSM_BINARY << "\nout: " << P("out") << "\nthreads: 2\n"
      << "offices:\n  - {name: small, people: 2, days: 7, seed: 3, classifiers: [0.8]}\n"
      << "timelines:\n  - {name: p1, path: " << P("recorded/timelines/p1")
      << ", classifiers: [0.2, matrix]}\n"
      << "worlds:\n  - {name: drawn, world: configs/worlds/drawn-office/world.yaml, days: "
      << world_days << "}\n";
  }
};

TEST_F(Workflow, RunsTheManifestAndRedoesOnlyWhatChanged) {
  if (!HaveSnakemake()) GTEST_SKIP() << "no snakemake on PATH (scripts/setup.sh installs it)";
  // A "recorded" timeline: one of a generated office's, read as a data set of its own.
  ASSERT_EQ(Hsm({"generate", "office", "--people", "2", "--days", "7", "--seed", "5", "--quiet",
                 "--out", P("recorded")})
                .exit_code,
            0);
  const std::string manifest = P("manifest.yaml");
  WriteManifest(manifest, 1);
  const RunResult r = Snakemake(manifest, {"-q"});
  ASSERT_EQ(r.exit_code, 0) << r;

  const Json figures = ReadJson(P("out/report/figures.json"));
  EXPECT_EQ(figures["format"], "hsm.figures");
  for (const char* name :
       {"offices/small/pooled accuracy, classifier 0.8, auto", "offices/small/replay accuracy",
        "timelines/p1/pooled accuracy, classifier matrix, auto",
        "timelines/p1/replay mean log-loss", "worlds/drawn/no-history ratio to oracle"}) {
    ASSERT_TRUE(figures["figures"].contains(name)) << name << "\n" << figures.dump(1);
    const double v = figures["figures"][name].get<double>();
    EXPECT_TRUE(v >= 0 && v <= 1.5) << name << " = " << v;
  }
  EXPECT_NE(ReadFile(P("out/report/report.md")).find("## timelines/p1: eval"), std::string::npos);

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

TEST_F(Workflow, ABadManifestIsRefusedNamingTheEntry) {
  if (!HaveSnakemake()) GTEST_SKIP() << "no snakemake on PATH (scripts/setup.sh installs it)";
  const std::string manifest = P("bad.yaml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"timelines:\n  - {name: aruba, path: x, clasifiers: [0.2]}\n",
       "timelines[0]: unknown key(s) ['clasifiers']"},
      {"skeletons:\n  - {name: k, path: skeletons/kard}\n",
       "skeletons[0]: missing ['format', 'mapping']"},
      {"worlds:\n  - {name: a/b, world: w.yaml}\n", "worlds[0]: name 'a/b' has a '/'"},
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
