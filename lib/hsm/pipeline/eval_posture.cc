#include "hsm/pipeline/eval_posture.h"

#include <cmath>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/eval/posture_eval.h"
#include "hsm/eval/report.h"
#include "hsm/pipeline/skeleton_config.h"

namespace hsm::pipeline {
namespace {

// eval::Fixed, "–" for a recall without frames (NaN).
std::string Fixed(double v, int digits = 3) {
  return std::isfinite(v) ? eval::Fixed(v, digits) : "–";
}

// "0.962 / 0.997 (0.980)": sitting recall / standing recall (balanced accuracy).
std::string Cell(const eval::PostureScore& s) {
  return Fixed(s.SittingRecall()) + " / " + Fixed(s.StandingRecall()) + " (" + Fixed(s.Balanced()) +
         ")";
}

}  // namespace

void RunEvalPosture(const EvalPostureOptions& f) {
  SetQuiet(f.run.quiet);
  HSM_CHECK(!f.tables.empty(), UsageError, "give at least one feature table");
  HSM_CHECK(f.truth.size() == 1 || f.truth.size() == f.tables.size(), UsageError,
            "give one --truth for every feature table, or one for all (", f.tables.size(),
            " tables, ", f.truth.size(), " truth files)");
  HSM_CHECK(std::isfinite(f.edge_fraction) && f.edge_fraction > 0 && f.edge_fraction <= 0.5,
            UsageError, "--edge-fraction must be in (0, 0.5], got ", f.edge_fraction);
  const Config cfg = LoadConfig(f.run);
  const SkeletonConfig sc = ReadSkeletonConfig(cfg);
  cfg.Finish();

  std::vector<eval::PostureTruthSet> sets;
  for (size_t i = 0; i < f.tables.size(); ++i) {
    const NamedPath np = ParseNamedPath(f.tables[i]);
    for (const auto& s : sets)
      HSM_CHECK(s.name != np.name, UsageError, "two feature tables are named '", np.name,
                "' (name them NAME=PATH)");
    sets.push_back(
        {np.name, perception::ReadFeatureTable(np.path), f.truth[f.truth.size() == 1 ? 0 : i]});
    bool body = false;
    for (const auto& r : sets.back().table.rows) body = body || r.features.legs_seen;
    if (!body)
      LogWarning(np.path + ": no frame has its legs seen (a table written before the body " +
                 "columns, or legs never confident): the legs rule falls back to the head height");
  }
  const std::vector<eval::PostureRuleResult> results =
      eval::EvaluatePostureRules(sets, sc.features, f.edge_fraction);

  Json j = JsonHeader("posture-report", 1);
  j["edge_fraction"] = f.edge_fraction;
  j["skeleton_features"] = sc.features.ToJson();
  std::string md = "# Posture rules: sitting vs standing\n\n";
  md += "Truth from each set's activities (`--truth`); the first and last " +
        Fixed(f.edge_fraction, 3) +
        " of a sit-down / stand-up clip are scored, its middle is not. Cells: sitting recall / "
        "standing recall (balanced accuracy).\n\n";
  md += "| data set | frames sitting / standing |";
  for (const auto& r : results)
    md += " " + r.rule + ", " + r.parameter + " " + Fixed(r.default_value, 0) + " |";
  md += "\n| --- | --- |";
  for (size_t k = 0; k < results.size(); ++k) md += " --- |";
  md += "\n";
  Json jsets = Json::array();
  for (size_t s = 0; s < sets.size(); ++s) {
    const eval::PostureScore& any = results[0].at_default[s];
    md += "| " + sets[s].name + " | " + std::to_string(any.sitting) + " / " +
          std::to_string(any.standing) + " |";
    Json js = {{"name", sets[s].name}, {"truth", sets[s].truth}};
    for (const auto& r : results) {
      md += internal::Concat(" ", Cell(r.at_default[s]), " |");
      Json rule = {{"at_default", r.at_default[s].ToJson()}};
      Json grid = Json::array();
      for (size_t g = 0; g < r.grid.size(); ++g)
        grid.push_back({{"value", r.grid[g]}, {"score", r.table[s][g].ToJson()}});
      rule["grid"] = grid;
      if (!r.chosen.empty()) {
        rule["held_out_chosen"] = r.chosen[s];
        rule["held_out"] = r.held_out[s].ToJson();
      }
      js[r.rule] = rule;
    }
    jsets.push_back(js);
    md += "\n";
  }
  j["data_sets"] = jsets;
  if (sets.size() >= 2) {
    md +=
        "\n## Leave one data set out\n\nEach rule's threshold chosen on the other sets (best "
        "mean balanced accuracy over the grid), scored on the set left out.\n\n"
        "| held-out set |";
    for (const auto& r : results) md += " " + r.rule + ": chosen | held-out |";
    md += "\n| --- |";
    for (size_t k = 0; k < results.size(); ++k) md += " ---: | --- |";
    md += "\n";
    for (size_t s = 0; s < sets.size(); ++s) {
      md += "| " + sets[s].name + " |";
      for (const auto& r : results)
        md += internal::Concat(" ", Fixed(r.chosen[s], 0), " | ", Cell(r.held_out[s]), " |");
      md += "\n";
    }
  }
  MakeDirs(f.run.out);
  WriteJsonFile(JoinPath(f.run.out, "posture-report.json"), j);
  AtomicWriteFile(JoinPath(f.run.out, "posture-report.md"), md);
  WriteProvenance(f.run.out, {{"tables", f.tables},
                              {"truth", f.truth},
                              {"edge_fraction", f.edge_fraction},
                              {"skeleton_features", sc.features.ToJson()}});
  for (size_t s = 0; s < sets.size(); ++s) {
    std::string line = sets[s].name + ": balanced accuracy";
    for (const auto& r : results)
      line += internal::Concat(" ", r.rule, " ", Fixed(r.at_default[s].Balanced()));
    LogInfo(line);
  }
  LogInfo("wrote " + JoinPath(f.run.out, "posture-report.md"));
}

}  // namespace hsm::pipeline
