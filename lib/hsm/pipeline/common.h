#pragma once
// What every command's pipeline shares: the run options every command takes (config file, output
// folder, seed, threads, quiet), provenance files, time-sorted observation logs, and the
// classifier-protocol reports of the training commands.
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/error.h"
#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/io/observation_log.h"

namespace hsm::eval {
struct ProtocolResult;  // eval/skeleton_eval.h: only the training commands include it
}  // namespace hsm::eval

namespace hsm::pipeline {

// The options every command takes (each command uses those that mean something for it).
struct RunOptions {
  std::string config;       // YAML config file ("" = none)
  std::string out = "out";  // output folder
  uint64_t seed = 1;        // random seed: same inputs and seed, same outputs
  int threads = 1;          // worker threads (results do not depend on it)
  bool quiet = false;       // no progress or info messages (errors still print)
};

// The config file (an empty Config when none was given); its limits: section (core/limits.h)
// becomes the limits in force.
Config LoadConfig(const RunOptions& r);
// The folder that relative paths in the config file are read from ("." without a file).
std::string ConfigDir(const RunOptions& r);
// Writes <out>/effective-config.json and <out>/VERSION (the hsm --version that produced it).
void WriteProvenance(const std::string& out_dir, const Json& effective_config);
// $HSM_DATA, default ../shared/data.
std::string DataDir();

// Runs `check` (an options struct's Check()) and reports its ConfigError as a UsageError: the
// option came from a flag. With `as_flag`, the message's first word, the option's field name, is
// given as the flag's ("test_days must ..." -> "--test-days must ...").
template <typename F>
void CheckAsUsage(F&& check, bool as_flag = false) {
  try {
    check();
  } catch (const ConfigError& e) {
    std::string what = e.what();
    if (as_flag) {
      for (size_t i = 0; i < what.size() && what[i] != ' '; ++i)
        if (what[i] == '_') what[i] = '-';
      what = "--" + what;
    }
    throw UsageError(what);
  }
}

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

// A data set argument NAME=PATH (unless the whole argument names an existing path), or PATH
// named after its folder ("out/kard/features.csv" -> kard), or with `is_folder` after PATH itself
// ("out/render-kard/" -> render-kard). UsageError when no name results.
struct NamedPath {
  std::string name, path;
};
NamedPath ParseNamedPath(const std::string& arg, bool is_folder = false);

// "a, b, c".
std::string Joined(const std::vector<std::string>& v);
// The items of a comma-separated flag value ("a,b,,c" -> a, b, c: empty items dropped).
std::vector<std::string> SplitList(const std::string& s);
// ".json" or ".hsmb" for a --map-format value (map-replay, map-merge, simulate); UsageError
// otherwise.
std::string MapFileExtension(const std::string& format);

// --protocol of the training commands: "all" = {lopo, lfo} (and lodo with `several_sets`),
// "none" = {}, or one of them; lodo (leave one data set out) needs several sets (UsageError
// otherwise).
std::vector<std::string> ParseProtocols(const std::string& protocol, bool several_sets = false);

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

}  // namespace hsm::pipeline
