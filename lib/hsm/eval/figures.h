#pragma once
// A run's headline figures and their comparison: what guards a nightly evaluation.
//
// A figure is a named number ("skeletons/kard/lopo accuracy, joint"). Figures come from
//   - a figures file (format hsm.figures, written by the workflow's report: {"figures": {name:
//     value}, "hsm_versions": [...]}), or a workflow output folder holding report/figures.json;
//   - a baselines file (YAML: `figures: {name: {value, tolerance | relative_tolerance,
//     better}}`), whose entries also carry the rule each figure is judged by.
// Comparing an old set with a new one, a figure has regressed when it moved in its worse
// direction by more than its tolerance, improved when it moved the other way by more, and holds
// otherwise; one of the old set absent from the new is missing, one only in the new is new.
#include <optional>
#include <string>
#include <vector>

#include "hsm/core/json.h"

namespace hsm::eval {

// How a figure is judged: the direction that is better, and how far it may move the other way.
struct FigureRule {
  bool higher_is_better = true;
  double tolerance = 0;  // absolute, or a fraction of the old value when `relative`
  bool relative = false;
  // The allowed move from `old_value` (the tolerance itself, or its fraction of |old_value|).
  double Allowed(double old_value) const;
};

// The rule a figure gets when no baseline gives one, from its name and value: lower is better
// for a loss ("log-loss" or "Brier" in the name), higher otherwise; a speed-up ("speed-up" in the
// name, a ratio of two timings of one run) may move by 25 % of its value, as timings on a shared
// machine do; a figure in [0, 1] (an accuracy, an F1, a ratio to the oracle) by 0.005; any other
// by 1 % of its size.
FigureRule DefaultFigureRule(const std::string& name, double value);

struct Figure {
  std::string name;
  double value = 0;
  std::optional<FigureRule> rule;  // given by a baselines file
};

struct FigureSet {
  std::string path;                   // the file read
  std::vector<std::string> versions;  // hsm versions that made the figures (figures files)
  std::vector<Figure> figures;        // in the file's order
  const Figure* Find(const std::string& name) const;
};

// Reads a figures file, a baselines file (by its .yaml / .yml name) or a workflow output folder
// (its report/figures.json). IoError when it cannot be read; DataError naming the file and the
// figure for a value that is not a finite number, a rule key that is unknown or of the wrong
// kind, a figure named twice.
FigureSet ReadFigureSet(const std::string& path);

enum class FigureChange { kHolds, kRegressed, kImproved, kMissing, kNew };
const char* FigureChangeName(FigureChange c);  // "holds", "regressed", ...

struct FigureComparison {
  std::string name;
  std::optional<double> old_value, new_value;
  FigureRule rule;  // the old set's, else the new set's, else DefaultFigureRule of the old value
  FigureChange change = FigureChange::kHolds;
};

// Every figure of `old_set` (in its order) and then those only in `new_set`.
std::vector<FigureComparison> CompareFigureSets(const FigureSet& old_set, const FigureSet& new_set);

// {"format": "hsm.figure-comparison", "old", "new", "counts": {change: n}, "figures": [{name,
// old, new, change, better, tolerance, relative}]}.
Json FigureComparisonToJson(const FigureSet& old_set, const FigureSet& new_set,
                            const std::vector<FigureComparison>& rows);
// A summary line and a Markdown table of the rows that did not hold (every row with `all`).
std::string FigureComparisonToText(const FigureSet& old_set, const FigureSet& new_set,
                                   const std::vector<FigureComparison>& rows, bool all);
// A baselines file (YAML, the format ReadFigureSet reads) of `new_set`'s values, each figure with
// the rule it was compared by: a rule a baselines file gave is kept, the others are defaults.
std::string BaselinesYaml(const FigureSet& new_set, const std::vector<FigureComparison>& rows);

}  // namespace hsm::eval
