#include "hsm/pipeline/fit_logistic.h"

#include <cmath>
#include <sstream>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/eval/report.h"
#include "hsm/io/csv.h"
#include "hsm/io/observation_log.h"
#include "hsm/viz/render.h"

namespace hsm::pipeline {
namespace {

// A source name as a file-name part: [A-Za-z0-9._-] kept, anything else '_'.
std::string FileSafe(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  return out;
}

Json NumberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

std::vector<eval::EvidenceSample> ReadEvidenceSamplesCsv(
    const std::string& path, const std::string& label_column,
    const std::vector<std::string>& value_columns, const std::string& group_column) {
  HSM_CHECK(!value_columns.empty(), ConfigError, path,
            ": name the evidence value column(s) to fit (--source)");
  const io::CsvTable t = io::ReadCsv(path);
  const int lc = t.Column(label_column);
  const int gc = group_column.empty() ? -1 : t.Column(group_column);
  std::vector<int> vc;
  for (const auto& c : value_columns) vc.push_back(t.Column(c));
  std::vector<eval::EvidenceSample> out;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string where = path + ":" + std::to_string(t.lines[r]) + ": ";
    const std::string& label = t.rows[r][lc];
    if (label.empty()) continue;  // unlabelled (e.g. an unannotated frame)
    for (size_t s = 0; s < vc.size(); ++s) {
      if (t.rows[r][vc[s]].empty()) continue;
      out.push_back(
          {value_columns[s], t.Number(r, vc[s]), label, gc >= 0 ? t.rows[r][gc] : "", where});
    }
  }
  return out;
}

std::vector<eval::EvidenceSample> ReadEvidenceSamplesLog(const std::string& path,
                                                         const LabelSet& labels,
                                                         const std::vector<std::string>& sources) {
  io::ObservationLogReader reader(path, labels);
  std::vector<eval::EvidenceSample> out;
  io::Observation o;
  auto take = [&](const std::vector<io::EvidenceTerm>& terms,
                  const std::optional<std::string>& truth, long line) {
    if (!truth) return;
    for (const auto& term : terms) {
      if (!term.value) continue;
      if (!sources.empty() &&
          std::find(sources.begin(), sources.end(), term.source) == sources.end())
        continue;
      out.push_back(
          {term.source, *term.value, *truth, path, path + ":" + std::to_string(line) + ": "});
    }
  };
  while (reader.Next(&o)) {
    take(o.evidence, o.truth, o.line);
    for (const auto& p : o.people) take(p.evidence, p.truth, o.line);
  }
  return out;
}

std::string WriteFitLogistic(const std::string& dir, const LabelSet& labels,
                             const std::vector<eval::SourceFitReport>& reports,
                             const eval::FitLogisticOptions& o) {
  MakeDirs(dir);
  Json model = JsonHeader("logistic", 1);
  model["labels"] = labels.names();
  Json sources = Json::object();
  Json report = JsonHeader("fit-logistic-report", 1);
  report["labels"] = labels.names();
  report["options"] = o.ToJson();
  Json rsources = Json::object();
  std::ostringstream md;
  md << "# hsm fit-logistic\n\nThe eq. 2.5 model P(E = e | C) of each evidence source, fitted by "
        "maximum likelihood (L2 "
     << o.fit.l2
     << " on the standardised slope). The written model (`logistic.json`) is fitted on every "
        "sample; the held-out figures come from a model fitted on the training part only.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const eval::SourceFitReport& r : reports) {
    perception::LogisticModel m(labels.size());
    m.Set(r.source, r.model.params);
    const perception::LogisticParams& p = m.sources().at(r.source);
    Json b = Json::array();
    for (double v : p.b) b.push_back(NumberOrNull(v));
    std::vector<std::string> class_names;
    Json classes = Json::array();
    for (size_t c = 0; c < r.classes.size(); ++c) {
      class_names.push_back(r.classes[c].name);
      std::vector<std::string> members;
      for (int e : r.classes[c].contexts) members.push_back(labels.name(e));
      classes.push_back(
          {{"name", r.classes[c].name}, {"contexts", members}, {"samples", r.class_counts[c]}});
    }
    sources[r.source] = {{"w", p.w}, {"intercept", p.intercept}, {"b", b}, {"classes", classes}};
    Json s = {{"samples", static_cast<int64_t>(r.values.size())},
              {"range", {r.min_value, r.max_value}},
              {"classes", classes},
              {"fit",
               {{"converged", r.model.converged},
                {"iterations", r.model.iterations},
                {"log_likelihood", r.model.train_log_likelihood},
                {"mean", r.model.mean},
                {"sd", r.model.sd}}},
              {"split", r.split},
              {"train_samples", r.train_samples},
              {"test_samples", r.test_samples},
              {"test_groups", r.test_groups},
              {"train", r.train.ToJson(class_names)}};
    if (r.test_samples > 0) s["test"] = r.test.ToJson(class_names);
    rsources[r.source] = s;
    const learn::EvidenceScore& shown = r.test_samples > 0 ? r.test : r.train;
    const std::string stem = FileSafe(r.source);
    const std::string which = r.test_samples > 0 ? "held-out" : "training";
    viz::RenderReliabilityDiagram(shown.reliability, r.source + ": " + which + " calibration",
                                  JoinPath(dir, "reliability-" + stem + ".png"));
    const double pad = 0.05 * std::max(1e-9, r.max_value - r.min_value);
    viz::RenderEvidenceCurves(r.model.model, class_names, r.min_value - pad, r.max_value + pad,
                              r.values, r.sample_classes, r.source + ": P(class | C), eq. 2.5",
                              r.source + " (C)", JoinPath(dir, "curves-" + stem + ".png"));
    std::string counts;
    for (size_t c = 0; c < r.classes.size(); ++c)
      counts += (c ? ", " : "") + r.classes[c].name + " " + std::to_string(r.class_counts[c]);
    rows.push_back({r.source, counts, r.split, std::to_string(r.test_samples),
                    eval::Fixed(shown.mean_log_likelihood, 4),
                    eval::Fixed(shown.baseline_mean_log_likelihood, 4),
                    eval::Fixed(shown.accuracy, 3), eval::Fixed(shown.reliability.ece, 3)});
  }
  model["sources"] = sources;
  report["sources"] = rsources;
  WriteJsonFile(JoinPath(dir, "logistic.json"), model);
  WriteJsonFile(JoinPath(dir, "fit-report.json"), report);
  md << eval::MarkdownTable({"source", "samples per class", "split", "held-out samples",
                             "mean log-lik.", "no-evidence log-lik.", "accuracy", "ECE"},
                            rows)
     << "\nWith no held-out split (test_fraction 0) the figures are on the training samples. "
        "\"no-evidence\" is the log-likelihood of the training class frequencies alone: the "
        "evidence helps by the difference. Pictures: reliability-<source>.png (calibration), "
        "curves-<source>.png (the fitted P(class | C)).\n\n## Parameters (eq. 2.5, per "
        "context)\n\n";
  for (const eval::SourceFitReport& r : reports) {
    perception::LogisticModel m(labels.size());
    m.Set(r.source, r.model.params);
    const perception::LogisticParams& p = m.sources().at(r.source);
    std::vector<std::vector<std::string>> prow;
    for (int e = 0; e < labels.size(); ++e)
      prow.push_back({labels.name(e), eval::Fixed(p.w[e], 4), eval::Fixed(p.intercept[e], 4),
                      std::isfinite(p.b[e]) ? eval::Fixed(p.b[e], 4) : "-"});
    md << "### " << r.source << "\n\n"
       << eval::MarkdownTable({"context", "w", "intercept", "b"}, prow) << "\n";
  }
  const std::string text = md.str();
  AtomicWriteFile(JoinPath(dir, "fit-report.md"), text);
  return text;
}

void RunFitLogistic(const FitLogisticCommandOptions& f) {
  SetQuiet(f.run.quiet);
  HSM_CHECK(!f.csv.empty() || !f.logs.empty(), UsageError,
            "give labelled samples: --csv FILE and/or --log FILE");
  const LabelSet labels = f.labels.empty() ? LabelSet::OfficeContexts() : [&] {
    try {
      return LabelSet(SplitList(f.labels));
    } catch (const ConfigError& e) {
      throw UsageError(std::string("--labels: ") + e.what());
    }
  }();
  eval::FitLogisticOptions o = f.options;
  o.seed = f.run.seed;
  for (const auto& spec : f.group_specs) {
    const size_t eq = spec.find('=');
    HSM_CHECK(eq != std::string::npos && eq > 0 && eq + 1 < spec.size(), UsageError, "--group '",
              spec, "': expected NAME=CONTEXT,CONTEXT,...");
    o.groups.push_back({spec.substr(0, eq), SplitList(spec.substr(eq + 1))});
  }
  CheckAsUsage([&] { o.Check(); });
  std::vector<eval::EvidenceSample> samples;
  for (const auto& path : f.csv) {
    auto s = ReadEvidenceSamplesCsv(path, f.label_column, f.sources, f.group_column);
    samples.insert(samples.end(), s.begin(), s.end());
  }
  for (const auto& path : f.logs) {
    auto s = ReadEvidenceSamplesLog(path, labels, f.sources);
    samples.insert(samples.end(), s.begin(), s.end());
  }
  std::vector<eval::SourceFitReport> reports;
  CheckAsUsage([&] { reports = eval::FitLogisticSources(samples, labels, o); });
  const std::string& out = f.run.out;
  WriteFitLogistic(out, labels, reports, o);
  WriteProvenance(out, {{"fit_logistic", o.ToJson()},
                        {"csv", f.csv},
                        {"logs", f.logs},
                        {"sources", f.sources},
                        {"label_column", f.label_column},
                        {"group_column", f.group_column},
                        {"labels", labels.names()}});
  for (const auto& r : reports) {
    const learn::EvidenceScore& s = r.test_samples > 0 ? r.test : r.train;
    LogInfo(internal::Concat(r.source, ": ", r.values.size(), " samples, ",
                             r.test_samples > 0 ? "held-out" : "training", " accuracy ", s.accuracy,
                             ", mean log-likelihood ", s.mean_log_likelihood, " (no evidence ",
                             s.baseline_mean_log_likelihood, "), ECE ", s.reliability.ece));
  }
  LogInfo("model -> " + JoinPath(out, "logistic.json") + ", report -> " +
          JoinPath(out, "fit-report.md"));
}

}  // namespace hsm::pipeline
