#pragma once
// Shared pieces of the hsm subcommands: the common flags and the command registry.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/eval/skeleton_eval.h"
#include "hsm/io/observation_log.h"

namespace hsm::app {

struct CommonFlags {
  std::string config;       // --config: YAML file
  std::string out = "out";  // --out: output folder
  uint64_t seed = 1;        // --seed
  int threads = 1;          // --threads
  bool quiet = false;       // --quiet
};

// A subcommand whose listing shows the first line of `help` and whose own --help shows the
// rest (details and examples) after the options.
CLI::App* AddCommand(CLI::App* parent, const std::string& name, const std::string& help);
// The common flags a command takes: --out and --quiet always, the others where they mean
// something for that command (no flag is accepted and then ignored).
enum CommonFlag : int { kConfigFlag = 1, kSeedFlag = 2, kThreadsFlag = 4 };
void AddCommonFlags(CLI::App* cmd, CommonFlags* f, const std::string& default_out,
                    int which = kConfigFlag | kSeedFlag | kThreadsFlag);
// The --config file (an empty Config when none was given).
Config LoadConfig(const CommonFlags& f);
// Writes <out>/effective-config.json and <out>/VERSION (the hsm --version that produced it).
void WriteProvenance(const std::string& out_dir, const Json& effective_config);
// $HSM_DATA, default ../shared/data.
std::string DataDir();

// Wall-clock seconds since t0 (a command's own timing lines and timing.json).
inline double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Observation-log records gathered out of time order (sequences recorded side by side):
// WriteSorted writes them stably sorted by t.
struct TimedRecord {
  double t;
  int sequence;
  io::Observation obs;
};
void WriteSorted(const std::string& path, const LabelSet& labels,
                 std::vector<TimedRecord>* records);

// A classifier protocol's report: its JSON into protocols[r.protocol], its Markdown section
// appended to `md`, its seconds into timing[<protocol>_s]; per system a log line and the pooled
// confusion matrix as <out>/confusion-<protocol>-<system>.png, linked from `md`.
void ReportProtocol(const eval::ProtocolResult& r, const LabelSet& labels, const std::string& title,
                    const std::string& out, Json* protocols, Json* timing, std::string* md);

// Runs each protocol with a progress line of its folds (`run` passes its fold callback on to
// eval's Run*Protocol) and reports it (ReportProtocol) into (*report)["protocols"].
using ProtocolRun = std::function<eval::ProtocolResult(
    const std::string& protocol, const std::function<void(int, int)>& fold_progress)>;
void RunAndReportProtocols(const std::vector<std::string>& protocols, const ProtocolRun& run,
                           const LabelSet& labels, const std::string& title, const std::string& out,
                           Json* report, Json* timing, std::string* md);

// The end of a training command: timing["total_s"], then report.json, report.md, timing.json and
// the provenance (WriteProvenance) into `out`, and a log line naming the model and the report.
void WriteTrainingReport(const std::string& out, const Json& report, const std::string& md,
                         Json* timing, const Json& effective_config, const std::string& model_path,
                         std::chrono::steady_clock::time_point start);

// Each cmd_<name>.cc defines one of these; main.cc calls them all.
void RegisterMapReplay(CLI::App& app);
void RegisterMapQuery(CLI::App& app);
void RegisterMapMerge(CLI::App& app);
void RegisterEval(CLI::App& app);
void RegisterGenerate(CLI::App& app);
void RegisterExtract(CLI::App& app);
void RegisterTrain(CLI::App& app);
void RegisterClassify(CLI::App& app);
void RegisterFitLogistic(CLI::App& app);
void RegisterSimulate(CLI::App& app);
void RegisterPlan(CLI::App& app);
void RegisterRender(CLI::App& app);
// The `extract groups` subcommand (cmd_extract_groups.cc), added by RegisterExtract.
void RegisterExtractGroups(CLI::App* extract);
// The `extract rgbd` subcommand (cmd_extract_rgbd.cc), added by RegisterExtract.
void RegisterExtractRgbd(CLI::App* extract);
// The `train hog` subcommand (cmd_train_hog.cc), added by RegisterTrain.
void RegisterTrainHog(CLI::App* train);
// The `eval groups` subcommand (cmd_eval_groups.cc), added by RegisterEval.
void RegisterEvalGroups(CLI::App* eval);

}  // namespace hsm::app
