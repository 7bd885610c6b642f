// hsm fit-logistic: the eq. 2.5 evidence model P(E | C) of scalar evidence sources, fitted by
// maximum likelihood from labelled samples, with held-out calibration.
#include <sstream>

#include "common.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/eval/evidence_fit_report.h"

namespace hsm::app {
namespace {

struct FitLogisticFlags {
  CommonFlags common;
  std::vector<std::string> csv, logs, sources, group_specs;
  std::string label_column = "truth", group_column, labels;
  eval::FitLogisticOptions options;
};

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

void RunFitLogistic(FitLogisticFlags& f) {
  SetQuiet(f.common.quiet);
  HSM_CHECK(!f.csv.empty() || !f.logs.empty(), UsageError,
            "give labelled samples: --csv FILE and/or --log FILE");
  const LabelSet labels = f.labels.empty() ? LabelSet::OfficeContexts() : [&] {
    try {
      return LabelSet(SplitList(f.labels));
    } catch (const ConfigError& e) {
      throw UsageError(std::string("--labels: ") + e.what());
    }
  }();
  eval::FitLogisticOptions& o = f.options;
  o.seed = f.common.seed;
  for (const auto& spec : f.group_specs) {
    const size_t eq = spec.find('=');
    HSM_CHECK(eq != std::string::npos && eq > 0 && eq + 1 < spec.size(), UsageError, "--group '",
              spec, "': expected NAME=CONTEXT,CONTEXT,...");
    o.groups.push_back({spec.substr(0, eq), SplitList(spec.substr(eq + 1))});
  }
  try {
    o.Check();
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  std::vector<eval::EvidenceSample> samples;
  for (const auto& path : f.csv) {
    auto s = eval::ReadEvidenceSamplesCsv(path, f.label_column, f.sources, f.group_column);
    samples.insert(samples.end(), s.begin(), s.end());
  }
  for (const auto& path : f.logs) {
    auto s = eval::ReadEvidenceSamplesLog(path, labels, f.sources);
    samples.insert(samples.end(), s.begin(), s.end());
  }
  std::vector<eval::SourceFitReport> reports;
  try {
    reports = eval::FitLogisticSources(samples, labels, o);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  const std::string& out = f.common.out;
  eval::WriteFitLogistic(out, labels, reports, o);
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

}  // namespace

void RegisterFitLogistic(CLI::App& app) {
  static FitLogisticFlags flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      &app, "fit-logistic",
      "Fit the eq. 2.5 evidence model P(context | C) of scalar evidence by maximum likelihood.\n"
      "For each evidence source C (a CSV value column, or the 'value' terms of observation logs\n"
      "whose record or person carries a 'truth'), fits w_e and b_e of thesis eq. 2.5 by\n"
      "L2-regularised multinomial logistic regression (Newton; reference class fixed). A sample\n"
      "label is a context or a --group of contexts (e.g. alone=...), whose probability is\n"
      "shared evenly among its contexts. Writes <out>/logistic.json (format hsm.logistic: give\n"
      "it to hsm map-replay as the mapping config's logistic_model), fit-report.md / .json with\n"
      "held-out log-likelihood, accuracy and expected calibration error, and per source\n"
      "reliability-<source>.png and curves-<source>.png. The held-out part is whole groups\n"
      "(--group-column, e.g. a sequence) when given, else a stratified random share; the written\n"
      "model is refitted on every sample.\n\n"
      "Examples:\n"
      "  hsm fit-logistic --csv out/groups/people.csv --source H.mprox --source H.ord \\\n"
      "      --group alone=concentrating,tired,relaxed,napping,neutral --out out/fit\n"
      "  (people.csv labels people 'social' or 'alone'; alone is every other context)\n"
      "  hsm fit-logistic --log evidence.jsonl --source H.mprox --allow-absent --out out/fit");
  AddCommonFlags(c, &f->common, "out/fit-logistic", kSeedFlag);
  c->add_option("--csv", f->csv, "labelled samples: CSV with a header")->check(CLI::ExistingFile);
  c->add_option("--log", f->logs, "labelled samples: observation log(s) (JSONL)")
      ->check(CLI::ExistingFile);
  c->add_option("--source", f->sources,
                "evidence source(s) to fit: CSV value columns (required with --csv); for logs a "
                "filter (default: every source with values)");
  c->add_option("--label-column", f->label_column, "CSV column of the sample labels")
      ->capture_default_str();
  c->add_option("--group-column", f->group_column,
                "CSV column naming each sample's group (e.g. sequence): held out whole");
  c->add_option("--labels", f->labels,
                "the model's contexts, comma separated (default: the six office contexts)");
  c->add_option("--group", f->group_specs,
                "NAME=CONTEXT,CONTEXT,...: a sample label meaning any of these contexts");
  c->add_flag("--allow-absent", f->options.allow_absent,
              "contexts without samples get probability ~e^-40 instead of an error");
  c->add_option("--test-fraction", f->options.test_fraction,
                "held-out share in [0, 1); 0: evaluate on the training samples")
      ->capture_default_str();
  c->add_option("--l2", f->options.fit.l2, "L2 penalty on the standardised slopes")
      ->capture_default_str();
  c->add_option("--bins", f->options.bins, "reliability-diagram bins")->capture_default_str();
  c->callback([f] { RunFitLogistic(*f); });
}

}  // namespace hsm::app
