#include "hsm/pipeline/common.h"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "hsm/core/file.h"
#include "hsm/core/limits.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/core/version.h"
#include "hsm/eval/skeleton_eval.h"
#include "hsm/viz/render.h"

namespace hsm::pipeline {

Config LoadConfig(const RunOptions& r) {
  Config c = r.config.empty() ? Config() : Config::LoadFile(r.config);
  SetLimits(Limits::FromConfig(c));  // every command's config may hold a limits: section
  return c;
}

std::string ConfigDir(const RunOptions& r) { return r.config.empty() ? "." : DirName(r.config); }

void WriteProvenance(const std::string& out_dir, const Json& effective_config) {
  MakeDirs(out_dir);
  Json j = JsonHeader("effective-config", 1);
  j["config"] = effective_config;
  WriteJsonFile(JoinPath(out_dir, "effective-config.json"), j);
  AtomicWriteFile(JoinPath(out_dir, "VERSION"), std::string("hsm ") + VersionString() + "\n");
}

std::string DataDir() {
  const char* d = std::getenv("HSM_DATA");
  return d && *d ? d : "../shared/data";
}

void WriteSorted(const std::string& path, const LabelSet& labels,
                 std::vector<TimedRecord>* records) {
  std::stable_sort(records->begin(), records->end(),
                   [](const TimedRecord& a, const TimedRecord& b) { return a.t < b.t; });
  io::ObservationLogWriter w(path, labels);
  for (const TimedRecord& r : *records) w.Write(r.obs);
  w.Close();
}

std::vector<std::string> ParseProtocols(const std::string& protocol, bool several_sets) {
  if (protocol == "all")
    return several_sets ? std::vector<std::string>{"lopo", "lfo", "lodo"}
                        : std::vector<std::string>{"lopo", "lfo"};
  if (protocol == "none") return {};
  HSM_CHECK(protocol != "lodo" || several_sets, UsageError,
            "--protocol lodo (leave one data set out) needs the feature tables of at least two "
            "data sets");
  HSM_CHECK(protocol == "lopo" || protocol == "lfo" || protocol == "lodo", UsageError,
            "--protocol must be lopo, lfo, ", several_sets ? "lodo, " : "", "all or none (got '",
            protocol, "')");
  return {protocol};
}

void ReportProtocol(const eval::ProtocolResult& r, const LabelSet& labels, const std::string& title,
                    const std::string& out, Json* protocols, Json* timing, std::string* md) {
  const std::string& p = r.protocol;
  (*protocols)[p] = eval::ProtocolToJson(r, labels);
  md->append(eval::ProtocolMarkdown(r, labels));
  (*timing)[p + "_s"] = r.seconds;
  for (const eval::SystemResult& s : r.systems) {
    const learn::MeanAndStd m = learn::MeanStd(s.fold_accuracy);
    const learn::MeanAndStd sm = learn::MeanStd(s.fold_smoothed_accuracy);
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s %s: accuracy %.3f ± %.3f over %d folds, macro-F1 %.3f; smoothed %.3f ± %.3f",
                  p.c_str(), s.name.c_str(), m.mean, m.std, m.n, s.pooled.macro_f1(), sm.mean,
                  sm.std);
    LogInfo(line);
    const std::string png = JoinPath(out, "confusion-" + p + "-" + s.name + ".png");
    std::snprintf(line, sizeof line, "%s %s, %s: accuracy %.3f ± %.3f", title.c_str(),
                  p == "lopo" ? "LOPO" : "LFO", s.name.c_str(), m.mean, m.std);
    viz::RenderConfusionMatrix(s.pooled, labels.names(), line, png);
    md->append("![" + p + " " + s.name + "](" + png.substr(png.rfind('/') + 1) + ")\n\n");
  }
}

void RunAndReportProtocols(const std::vector<std::string>& protocols, const ProtocolRun& run,
                           const LabelSet& labels, const std::string& title, const std::string& out,
                           Json* report, Json* timing, std::string* md) {
  Json protocols_json = Json::object();
  for (const std::string& p : protocols) {
    std::optional<Progress> bar;  // made at the first report, which gives the fold count
    const eval::ProtocolResult r = run(p, [&](int done, int total) {
      if (!bar) bar.emplace(p + " folds", total);
      bar->Update(done);
    });
    if (bar) bar->Finish();
    ReportProtocol(r, labels, title, out, &protocols_json, timing, md);
  }
  (*report)["protocols"] = protocols_json;
}

void WriteTrainingReport(const std::string& out, const Json& report, const std::string& md,
                         Json* timing, const Json& effective_config, const std::string& model_path,
                         std::chrono::steady_clock::time_point start) {
  (*timing)["total_s"] = SecondsSince(start);
  WriteJsonFile(JoinPath(out, "report.json"), report);
  AtomicWriteFile(JoinPath(out, "report.md"), md);
  WriteJsonFile(JoinPath(out, "timing.json"), *timing);
  WriteProvenance(out, effective_config);
  LogInfo(internal::Concat("model -> ", model_path, ", report -> ", JoinPath(out, "report.md"),
                           " (", SecondsSince(start), " s)"));
}

NamedPath ParseNamedPath(const std::string& arg, bool is_folder) {
  NamedPath n;
  n.path = arg;
  if (const size_t eq = arg.find('='); eq != std::string::npos && !FileExists(arg)) {
    n.name = arg.substr(0, eq);
    n.path = arg.substr(eq + 1);
  } else {
    std::string dir = is_folder ? arg : DirName(arg);
    while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
    n.name = dir.substr(dir.find_last_of('/') + 1);
  }
  HSM_CHECK(!n.name.empty() && n.name != "." && n.name != "..", UsageError, arg,
            ": name the data set (NAME=", n.path, ")");
  return n;
}

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string Joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string MapFileExtension(const std::string& format) {
  if (format == "json") return ".json";
  if (format == "binary") return ".hsmb";
  throw UsageError("--map-format must be json or binary, got '" + format + "'");
}

}  // namespace hsm::pipeline
