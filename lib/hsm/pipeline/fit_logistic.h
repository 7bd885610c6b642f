#pragma once
// hsm fit-logistic: the eq. 2.5 evidence model P(E | C) of scalar evidence sources, fitted by
// maximum likelihood from labelled samples, with held-out calibration.
#include <string>
#include <vector>

#include "hsm/eval/evidence_fit_eval.h"
#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

// A CSV with a header: `label_column`, the value columns (each becomes the source of its name)
// and optionally `group_column` (empty: none). Rows with an empty label are unlabelled and
// skipped; empty value fields are skipped (a row may carry some sources only); other
// non-numbers are DataErrors naming file, line and column.
std::vector<eval::EvidenceSample> ReadEvidenceSamplesCsv(
    const std::string& path, const std::string& label_column,
    const std::vector<std::string>& value_columns, const std::string& group_column);

// An observation log: every evidence term with a "value" whose record (place records) or person
// (pose records) has a "truth"; the group is the log's path. `sources` (empty: all) filters.
std::vector<eval::EvidenceSample> ReadEvidenceSamplesLog(const std::string& path,
                                                         const LabelSet& labels,
                                                         const std::vector<std::string>& sources);

// Writes <dir>/logistic.json (hsm.logistic: labels, sources {w, intercept}, plus per source the
// eq. 2.5 thresholds "b" (null where w = 0) and the classes), fit-report.json
// (hsm.fit-logistic-report), fit-report.md, and per source reliability-<source>.png and
// curves-<source>.png. Returns the Markdown.
std::string WriteFitLogistic(const std::string& dir, const LabelSet& labels,
                             const std::vector<eval::SourceFitReport>& reports,
                             const eval::FitLogisticOptions& o);

struct FitLogisticCommandOptions {
  RunOptions run;                 // the common flags the command takes
  std::vector<std::string> csv;   // --csv: labelled samples: CSV with a header
  std::vector<std::string> logs;  // --log: labelled samples: observation log(s) (JSONL)
  // --source: evidence source(s) to fit: CSV value columns (required with --csv); for logs a filter
  // (default: every source with values)
  std::vector<std::string> sources;
  // --group: NAME=CONTEXT,CONTEXT,...: a sample label meaning any of these contexts
  std::vector<std::string> group_specs;
  std::string label_column = "truth";  // --label-column: CSV column of the sample labels
  // --group-column: CSV column naming each sample's group (e.g. sequence): held out whole
  std::string group_column;
  // --labels: the model's contexts, comma separated (default: the six office contexts)
  std::string labels;
  eval::FitLogisticOptions options;
};

// Runs `hsm fit-logistic` (docs/commands/groups.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunFitLogistic(const FitLogisticCommandOptions& o);

}  // namespace hsm::pipeline
