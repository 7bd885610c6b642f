#include "hsm/pipeline/eval_anomalies.h"

#include <cmath>
#include <mutex>
#include <optional>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/eval/anomaly_eval.h"
#include "hsm/io/timeline.h"
#include "hsm/learn/parallel.h"
#include "hsm/viz/render.h"

namespace hsm::pipeline {
namespace {

std::string Fixed(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

void RunEvalAnomalies(const EvalAnomaliesOptions& f) {
  SetQuiet(f.run.quiet);
  Config cfg = LoadConfig(f.run);
  const io::Timeline tl = io::LoadTimeline(f.dir);
  std::optional<io::LabelMapping> lm;
  if (!f.mapping.empty()) lm = io::LoadLabelMapping(f.mapping, tl.activity_names);
  const LabelSet context_labels = lm ? lm->to : LabelSet(tl.activity_names);
  const LabelSet place_labels(tl.location_names);
  eval::AnomalyEvalOptions o;
  o.context = mapping::ReadMappingOptions(cfg.Child("mapping"), ConfigDir(f.run), &context_labels);
  o.presence = o.context;
  o.presence.labels = place_labels;
  cfg.Finish();
  o.test_days = f.test_days;
  o.window_h = f.window_h;
  o.false_alarm_rate = f.false_alarm_rate;
  o.seed = f.run.seed;
  CheckAsUsage([&] { o.Check(tl); }, /*as_flag=*/true);
  HSM_CHECK(!f.kinds.empty(), UsageError, "--kinds: give at least one of context, absent, swap");
  for (const std::string& k : f.kinds)
    HSM_CHECK(k == "context" || k == "absent" || k == "swap", UsageError, "--kinds: unknown kind '",
              k, "' (context, absent or swap)");

  std::vector<eval::AnomalyKindResult> results(f.kinds.size());
  std::mutex log;
  learn::ParallelFor(static_cast<int>(f.kinds.size()), f.run.threads, [&](int i) {
    const auto& r = results[i] = eval::RunAnomalyKind(tl, lm ? &*lm : nullptr, f.kinds[i], o);
    std::lock_guard<std::mutex> lock(log);
    LogInfo(r.skipped.empty()
                ? internal::Concat(r.kind, ": ROC AUC ", Fixed(r.auc), " (per-slot frequencies ",
                                   Fixed(r.baseline_auc), ") over ", r.units.size(), " units")
                : internal::Concat(r.kind, ": skipped: ", r.skipped));
  });

  MakeDirs(f.run.out);
  Json kinds = Json::array();
  std::string csv = "kind,day,window,planted,score,minutes\n", md;
  md += "# Routine anomalies: " + f.dir + "\n\n";
  md += internal::Concat(
      "Test days: the last ", o.test_days, " of ", tl.days(), "; windows of ", Fixed(o.window_h, 2),
      " h; anomalies planted in a random half of the test days (seed ", o.seed,
      "); score: the mean surprisal of a unit's minutes under the maps' "
      "periodic priors (nats). Threshold: the score that flags ",
      Fixed(100 * o.false_alarm_rate, 1), " % of the units of the ", o.CalibrationDays(tl),
      " days before the test days (nothing planted there); its rates on the "
      "test units.\n\n");
  md += "| kind | units | planted | ROC AUC | per-slot frequencies AUC | threshold | TPR | FPR |\n";
  md += "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::vector<std::vector<std::pair<double, double>>> curves;
  std::vector<std::string> names;
  std::vector<double> aucs;
  for (const auto& r : results) {
    kinds.push_back(r.ToJson());
    if (!r.skipped.empty()) {
      md += "| " + r.kind + " | skipped: " + r.skipped + " | | | | | | |\n";
      continue;
    }
    long planted = 0;
    for (const auto& u : r.units) {
      planted += u.planted;
      csv += internal::Concat(r.kind, ",", u.day, ",", u.window, ",", u.planted ? 1 : 0, ",",
                              Fixed(u.score, 6), ",", u.minutes, "\n");
    }
    md += internal::Concat("| ", r.kind, " | ", r.units.size(), " | ", planted, " | ", Fixed(r.auc),
                           " | ", Fixed(r.baseline_auc), " | ", Fixed(r.threshold), " | ",
                           Fixed(r.test_tpr), " | ", Fixed(r.test_fpr), " |\n");
    std::vector<std::pair<double, double>> c;
    for (const auto& p : r.roc) c.emplace_back(p.fpr, p.tpr);
    curves.push_back(std::move(c));
    names.push_back(r.kind);
    aucs.push_back(r.auc);
  }
  Json report = JsonHeader("anomaly-eval", 1);
  report["dataset"] = f.dir;
  report["days"] = tl.days();
  report["test_days"] = o.test_days;
  report["window_h"] = o.window_h;
  report["seed"] = o.seed;
  report["kinds"] = kinds;
  WriteJsonFile(JoinPath(f.run.out, "anomalies.json"), report);
  AtomicWriteFile(JoinPath(f.run.out, "anomalies.csv"), csv);
  AtomicWriteFile(JoinPath(f.run.out, "anomalies.md"), md);
  viz::RenderRocCurves(curves, names, aucs, "Planted routine anomalies",
                       JoinPath(f.run.out, "roc.png"));
  Json effective = {{"mapping", o.context.ToJson()}, {"dataset", f.dir},
                    {"label_mapping", f.mapping},    {"test_days", o.test_days},
                    {"window_h", o.window_h},        {"seed", o.seed}};
  WriteProvenance(f.run.out, effective);
  LogInfo("report: " + JoinPath(f.run.out, "anomalies.md") + ", .json, .csv and roc.png");
}

}  // namespace hsm::pipeline
