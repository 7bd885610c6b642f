#include "hsm/eval/evidence_fit_report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/eval/render.h"
#include "hsm/eval/report.h"
#include "hsm/io/csv.h"
#include "hsm/io/observation_log.h"
#include "hsm/learn/cross_validation.h"

namespace hsm::eval {
namespace {

// A source name as a file-name part: [A-Za-z0-9._-] kept, anything else '_'.
std::string FileSafe(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  return out;
}

Json NumberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

// Test indices of the held-out split (ascending); empty when test_fraction is 0.
std::vector<int> HeldOut(const std::vector<int>& y, const std::vector<std::string>& groups,
                         const FitLogisticOptions& o, std::string* split) {
  const int n = static_cast<int>(y.size());
  if (o.test_fraction <= 0) {
    *split = "none";
    return {};
  }
  std::set<std::string> distinct(groups.begin(), groups.end());
  distinct.erase("");
  if (distinct.size() >= 2 &&
      std::none_of(groups.begin(), groups.end(), [](const std::string& g) { return g.empty(); })) {
    *split = "group";
    const int k = std::max(2, static_cast<int>(std::lround(1.0 / o.test_fraction)));
    return learn::GroupKFold(groups, k, o.seed).front().test;
  }
  *split = "stratified";
  return learn::LeaveFramesOut(n, o.test_fraction, 1, o.seed, y).front().test;
}

}  // namespace

std::vector<EvidenceSample> ReadEvidenceSamplesCsv(const std::string& path,
                                                   const std::string& label_column,
                                                   const std::vector<std::string>& value_columns,
                                                   const std::string& group_column) {
  HSM_CHECK(!value_columns.empty(), ConfigError, path,
            ": name the evidence value column(s) to fit (--source)");
  const io::CsvTable t = io::ReadCsv(path);
  const int lc = t.Column(label_column);
  const int gc = group_column.empty() ? -1 : t.Column(group_column);
  std::vector<int> vc;
  for (const auto& c : value_columns) vc.push_back(t.Column(c));
  std::vector<EvidenceSample> out;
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

std::vector<EvidenceSample> ReadEvidenceSamplesLog(const std::string& path, const LabelSet& labels,
                                                   const std::vector<std::string>& sources) {
  io::ObservationLogReader reader(path, labels);
  std::vector<EvidenceSample> out;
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

void FitLogisticOptions::Check() const {
  fit.Check();
  HSM_CHECK(test_fraction >= 0 && test_fraction < 1, ConfigError,
            "test_fraction must be in [0, 1) (got ", test_fraction, ")");
  HSM_CHECK(bins >= 1 && bins <= 1000, ConfigError, "bins must be in 1..1000 (got ", bins, ")");
}

Json FitLogisticOptions::ToJson() const {
  Json g = Json::object();
  for (const auto& [name, members] : groups) g[name] = members;
  return {{"l2", fit.l2},   {"max_iter", fit.max_iter},
          {"tol", fit.tol}, {"test_fraction", test_fraction},
          {"bins", bins},   {"allow_absent", allow_absent},
          {"groups", g},    {"seed", seed}};
}

std::vector<SourceFitReport> FitLogisticSources(const std::vector<EvidenceSample>& samples,
                                                const LabelSet& labels,
                                                const FitLogisticOptions& o) {
  o.Check();
  HSM_CHECK(!samples.empty(), DataError,
            "no labelled evidence samples (values with a ground-truth label) in the input");
  std::map<std::string, std::vector<const EvidenceSample*>> by_source;
  for (const auto& s : samples) by_source[s.source].push_back(&s);
  std::vector<SourceFitReport> reports;
  for (const auto& [source, list] : by_source) {
    SourceFitReport r;
    r.source = source;
    std::vector<std::string> names;
    for (const auto* s : list) names.push_back(s->label);
    // Unknown labels name the first sample that has one.
    for (const auto* s : list)
      if (!labels.Find(s->label) &&
          std::none_of(o.groups.begin(), o.groups.end(),
                       [&](const auto& g) { return g.first == s->label; }))
        learn::EvidenceClasses(labels, o.groups, {s->label}, true, s->where);
    r.classes = learn::EvidenceClasses(labels, o.groups, names, o.allow_absent, "");
    std::map<std::string, int> index;
    for (size_t c = 0; c < r.classes.size(); ++c) index[r.classes[c].name] = static_cast<int>(c);
    std::vector<double> c;
    std::vector<int> y;
    std::vector<std::string> groups;
    for (const auto* s : list) {
      c.push_back(s->value);
      y.push_back(index.at(s->label));
      groups.push_back(s->group);
    }
    r.class_counts.assign(r.classes.size(), 0);
    for (int v : y) ++r.class_counts[v];
    r.min_value = *std::min_element(c.begin(), c.end());
    r.max_value = *std::max_element(c.begin(), c.end());
    try {
      r.model = learn::FitEvidence(c, y, r.classes, labels.size(), o.fit);
      const std::vector<int> test = HeldOut(y, groups, o, &r.split);
      std::vector<char> is_test(c.size(), 0);
      for (int i : test) is_test[i] = 1;
      std::vector<double> ctr, cte;
      std::vector<int> ytr, yte;
      std::set<std::string> tg;
      for (size_t i = 0; i < c.size(); ++i) {
        (is_test[i] ? cte : ctr).push_back(c[i]);
        (is_test[i] ? yte : ytr).push_back(y[i]);
        if (is_test[i] && r.split == "group") tg.insert(groups[i]);
      }
      r.test_groups.assign(tg.begin(), tg.end());
      r.train_samples = static_cast<int64_t>(ctr.size());
      r.test_samples = static_cast<int64_t>(cte.size());
      const int kc = static_cast<int>(r.classes.size());
      const learn::EvidenceFit part =
          test.empty() ? r.model : learn::FitEvidence(ctr, ytr, r.classes, labels.size(), o.fit);
      const std::vector<double> freq = learn::ClassFrequencies(ytr, kc);
      r.train = learn::ScoreEvidence(part.model, ctr, ytr, freq, o.bins);
      if (!test.empty()) r.test = learn::ScoreEvidence(part.model, cte, yte, freq, o.bins);
    } catch (const DataError& e) {
      throw DataError("source '" + source + "': " + e.what());
    }
    r.values = std::move(c);
    r.sample_classes = std::move(y);
    reports.push_back(std::move(r));
  }
  return reports;
}

std::string WriteFitLogistic(const std::string& dir, const LabelSet& labels,
                             const std::vector<SourceFitReport>& reports,
                             const FitLogisticOptions& o) {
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
  for (const SourceFitReport& r : reports) {
    learn::LogisticModel m(labels.size());
    m.Set(r.source, r.model.params);
    const learn::LogisticParams& p = m.sources().at(r.source);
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
    RenderReliabilityDiagram(shown.reliability, r.source + ": " + which + " calibration",
                             JoinPath(dir, "reliability-" + stem + ".png"));
    const double pad = 0.05 * std::max(1e-9, r.max_value - r.min_value);
    RenderEvidenceCurves(r.model.model, class_names, r.min_value - pad, r.max_value + pad, r.values,
                         r.sample_classes, r.source + ": P(class | C), eq. 2.5", r.source + " (C)",
                         JoinPath(dir, "curves-" + stem + ".png"));
    std::string counts;
    for (size_t c = 0; c < r.classes.size(); ++c)
      counts += (c ? ", " : "") + r.classes[c].name + " " + std::to_string(r.class_counts[c]);
    rows.push_back({r.source, counts, r.split, std::to_string(r.test_samples),
                    Fixed(shown.mean_log_likelihood, 4),
                    Fixed(shown.baseline_mean_log_likelihood, 4), Fixed(shown.accuracy, 3),
                    Fixed(shown.reliability.ece, 3)});
  }
  model["sources"] = sources;
  report["sources"] = rsources;
  WriteJsonFile(JoinPath(dir, "logistic.json"), model);
  WriteJsonFile(JoinPath(dir, "fit-report.json"), report);
  md << MarkdownTable({"source", "samples per class", "split", "held-out samples", "mean log-lik.",
                       "no-evidence log-lik.", "accuracy", "ECE"},
                      rows)
     << "\nWith no held-out split (test_fraction 0) the figures are on the training samples. "
        "\"no-evidence\" is the log-likelihood of the training class frequencies alone: the "
        "evidence helps by the difference. Pictures: reliability-<source>.png (calibration), "
        "curves-<source>.png (the fitted P(class | C)).\n\n## Parameters (eq. 2.5, per "
        "context)\n\n";
  for (const SourceFitReport& r : reports) {
    learn::LogisticModel m(labels.size());
    m.Set(r.source, r.model.params);
    const learn::LogisticParams& p = m.sources().at(r.source);
    std::vector<std::vector<std::string>> prow;
    for (int e = 0; e < labels.size(); ++e)
      prow.push_back({labels.name(e), Fixed(p.w[e], 4), Fixed(p.intercept[e], 4),
                      std::isfinite(p.b[e]) ? Fixed(p.b[e], 4) : "-"});
    md << "### " << r.source << "\n\n"
       << MarkdownTable({"context", "w", "intercept", "b"}, prow) << "\n";
  }
  const std::string text = md.str();
  AtomicWriteFile(JoinPath(dir, "fit-report.md"), text);
  return text;
}

}  // namespace hsm::eval
