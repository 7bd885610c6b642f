#include "hsm/eval/report.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "hsm/core/file.h"
#include "hsm/core/json.h"

namespace hsm::eval {

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows) {
  std::string s = "|";
  for (const auto& h : header) s += " " + h + " |";
  s += "\n|";
  for (size_t i = 0; i < header.size(); ++i) s += i == 0 ? " --- |" : " ---: |";
  s += "\n";
  for (const auto& r : rows) {
    s += "|";
    for (const auto& c : r) s += " " + c + " |";
    s += "\n";
  }
  return s;
}

void WriteTimelineReport(const std::string& dir, const TimelineReportInfo& info,
                         const std::vector<TimelineResult>& results) {
  Json j = JsonHeader("timeline-report", 1);
  j["protocol"] = "ECAI-2016 temporal-context benchmark (Coppola et al.), self-training";
  j["dataset"] = info.dataset;
  j["days"] = info.days;
  j["labels"] = info.labels;
  j["learn_from"] = info.learn_from;
  j["classifier_mode"] = info.classifier_mode;
  j["seed"] = info.seed;
  Json rs = Json::array();
  for (const auto& r : results) rs.push_back(r.ToJson());
  j["results"] = rs;
  WriteJsonFile(JoinPath(dir, "timeline-report.json"), j);

  // Markdown: one row per variant, one column pair per classifier.
  std::vector<std::string> clfs, vars;
  std::map<std::pair<std::string, std::string>, const TimelineResult*> by;
  for (const auto& r : results) {
    if (std::find(clfs.begin(), clfs.end(), r.classifier) == clfs.end())
      clfs.push_back(r.classifier);
    if (std::find(vars.begin(), vars.end(), r.variant) == vars.end()) vars.push_back(r.variant);
    by[{r.variant, r.classifier}] = &r;
  }
  std::vector<std::string> header = {"variant"};
  for (const auto& c : clfs) {
    header.push_back("C=" + c + " pooled");
    header.push_back("C=" + c + " mean/day");
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& v : vars) {
    std::vector<std::string> row = {v};
    for (const auto& c : clfs) {
      auto it = by.find({v, c});
      if (it == by.end()) {
        row.insert(row.end(), {"", ""});
        continue;
      }
      row.push_back(Fixed(it->second->pooled_accuracy, 3));
      row.push_back(Fixed(it->second->mean_day_accuracy, 3));
    }
    rows.push_back(row);
  }
  long long scored = results.empty() ? 0 : results.front().scored;
  std::string md = "# ECAI-2016 temporal-context benchmark\n\n";
  md += "Dataset: `" + info.dataset + "`, " + std::to_string(info.days) + " days, " +
        std::to_string(info.labels.size()) + " labels, " + std::to_string(scored) +
        " scored minutes (true activity not None). Seed " + std::to_string(info.seed) + ".\n\n";
  md += "Protocol: for every scored minute the simulated classifier's likelihood (" +
        info.classifier_mode +
        " mode) is fused with the maps' priors and, in `+T` variants, the temporal term of "
        "eq. 2.18; the posterior is sampled to give the recognised label, which is scored; the "
        "historical maps learn from the " +
        info.learn_from +
        " only, never from the ground truth. `pooled` = correct / scored minutes over all "
        "days; `mean/day` = mean of the per-day accuracies.\n\n";
  md +=
      "Variants: `none` no prior; `T` transition term only (eq. 2.16); `day`, `day+week` "
      "historical maps of eq. 2.17 (Bayes filter, Table 3-1); `dirichlet` hsm's forgetting "
      "Dirichlet-count maps; `T-prior` hsm's transition term that carries the historical prior "
      "(fusion.periodic_mode: transition) instead of multiplying it in at every minute; "
      "`auto` the mapping config as it is (by default hsm's online model choice, which weighs "
      "its candidates by how well each predicted the classifier's evidence, per place); "
      "`candidate NAME` one of its candidates alone.\n\n";
  md += MarkdownTable(header, rows);
  // The model each place chose under `auto`, per classifier: the candidate with the largest
  // weight at the end, and that weight.
  std::vector<std::string> mc_header = {"place"};
  std::vector<const Json*> choices;  // per column: the model_choice of `auto` for a classifier
  for (const auto& c : clfs) {
    auto it = by.find({"auto", c});
    if (it == by.end() || it->second->model_choice.is_null()) continue;
    mc_header.push_back("C=" + c);
    choices.push_back(&it->second->model_choice);
  }
  std::map<std::string, std::vector<std::string>> mc_rows;  // place -> [place, column...]
  for (size_t i = 0; i < choices.size(); ++i)
    for (const auto& [place, cell] : (*choices[i])["cells"].items()) {
      auto& row = mc_rows[place];
      row.resize(choices.size() + 1);
      row[0] = place;
      double w = 0;
      for (double x : cell["weights"]) w = std::max(w, x);
      row[i + 1] = cell["chosen"].get<std::string>() + " (" + Fixed(w, 2) + ")";
    }
  if (!choices.empty()) {
    std::vector<std::vector<std::string>> table;
    for (auto& [place, row] : mc_rows) table.push_back(row);
    md += "\nModel chosen per place by `auto` (its weight at the end of the timeline):\n\n";
    md += MarkdownTable(mc_header, table);
  }
  md +=
      "\nReference (the benchmark's own code on aruba, pooled over 112 days): weak (0.2) none "
      "0.199, FreMEn-2 0.667, GMM-2 0.724; strong (0.8) none 0.800, FreMEn-2 0.945, GMM-2 "
      "0.954; dataset matrix GMM-2 0.966.\n";
  AtomicWriteFile(JoinPath(dir, "timeline-report.md"), md);
  // Wall times vary from run to run, so they live in their own file.
  Json timing = JsonHeader("timing", 1);
  Json tj = Json::array();
  for (const auto& r : results)
    tj.push_back({{"variant", r.variant},
                  {"classifier", r.classifier},
                  {"scored", r.scored},
                  {"seconds", r.seconds}});
  timing["runs"] = tj;
  WriteJsonFile(JoinPath(dir, "timing.json"), timing);
}

}  // namespace hsm::eval
