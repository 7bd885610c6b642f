#include "hsm/eval/figures.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/eval/report.h"

namespace hsm::eval {

namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

void AddFigure(FigureSet* set, std::set<std::string>* seen, Figure f) {
  if (!IsValidUtf8(f.name))  // a YAML file's names go into JSON (the comparison, the history)
    throw DataError(set->path + ": a figure's name is not valid UTF-8");
  if (!std::isfinite(f.value))
    throw DataError(set->path + ": figure '" + f.name + "' is not a finite number");
  if (!seen->insert(f.name).second)
    throw DataError(set->path + ": figure '" + f.name + "' is named twice");
  set->figures.push_back(std::move(f));
}

// A baselines file: figures: {name: {value, tolerance | relative_tolerance, better}}.
FigureSet ReadBaselines(const std::string& path) {
  FigureSet set;
  set.path = path;
  YAML::Node root;
  try {
    root = YAML::Load(ReadTextFile(path));
  } catch (const YAML::Exception& e) {
    throw DataError(path + ": not valid YAML: " + e.what());
  }
  const YAML::Node figures = root.IsMap() ? root["figures"] : YAML::Node();
  if (!figures || !figures.IsMap())
    throw DataError(path +
                    ": a baselines file has a `figures:` map of name: {value, tolerance, "
                    "better}");
  std::set<std::string> seen;
  for (const auto& kv : figures) {
    if (!kv.first.IsScalar())  // YAML allows a map or a list as a key
      throw DataError(path + ": figures: a figure's name is a " +
                      (kv.first.IsMap() ? "map" : "list") + ", not a string");
    const std::string name = kv.first.as<std::string>();
    const std::string where = path + ": figures.'" + name + "'";
    const YAML::Node& e = kv.second;
    if (!e.IsMap() || !e["value"])
      throw DataError(where + ": needs a value (and tolerance, better)");
    Figure f{name, 0, FigureRule{}};
    bool has_abs = false, has_rel = false;
    for (const auto& key : e) {
      if (!key.first.IsScalar()) throw DataError(where + ": a key that is not a string");
      const std::string k = key.first.as<std::string>();
      try {
        if (k == "value") {
          f.value = key.second.as<double>();
        } else if (k == "tolerance") {
          f.rule->tolerance = key.second.as<double>();
          has_abs = true;
        } else if (k == "relative_tolerance") {
          f.rule->tolerance = key.second.as<double>();
          f.rule->relative = has_rel = true;
        } else if (k == "better") {
          const std::string b = key.second.as<std::string>();
          if (b != "higher" && b != "lower")
            throw DataError(where + ".better: higher or lower, not '" + b + "'");
          f.rule->higher_is_better = b == "higher";
        } else {
          throw DataError(where + ": unknown key '" + k +
                          "' (known: value, tolerance, relative_tolerance, better)");
        }
      } catch (const YAML::Exception&) {
        throw DataError(where + "." + k + ": not a " + (k == "better" ? "word" : "number"));
      }
    }
    if (has_abs && has_rel) throw DataError(where + ": tolerance or relative_tolerance, not both");
    if (!std::isfinite(f.rule->tolerance) || f.rule->tolerance < 0)
      throw DataError(where + ": a tolerance is a number >= 0");
    if (!has_abs && !has_rel) {  // the direction given, the size of the move by default
      const bool higher = f.rule->higher_is_better;
      f.rule = DefaultFigureRule(name, f.value);
      if (e["better"]) f.rule->higher_is_better = higher;
    }
    AddFigure(&set, &seen, std::move(f));
  }
  return set;
}

// A figures file (format hsm.figures).
FigureSet ReadFiguresJson(const std::string& path) {
  const Json j = ReadJsonFile(path);
  CheckJsonFormat(j, "figures", 1, path);
  FigureSet set;
  set.path = path;
  if (!j.contains("figures") || !j["figures"].is_object())
    throw DataError(path + ": no `figures` object");
  if (j.contains("hsm_versions") && j["hsm_versions"].is_array())
    for (const Json& v : j["hsm_versions"])
      if (v.is_string()) set.versions.push_back(v.get<std::string>());
  std::set<std::string> seen;
  for (const auto& [name, v] : j["figures"].items()) {
    if (!v.is_number()) throw DataError(path + ": figure '" + name + "' is not a number");
    AddFigure(&set, &seen, Figure{name, v.get<double>(), std::nullopt});
  }
  return set;
}

}  // namespace

double FigureRule::Allowed(double old_value) const {
  return relative ? tolerance * std::fabs(old_value) : tolerance;
}

FigureRule DefaultFigureRule(const std::string& name, double value) {
  FigureRule r;
  r.higher_is_better =
      name.find("log-loss") == std::string::npos && name.find("Brier") == std::string::npos;
  if (name.find("speed-up") != std::string::npos) {
    r.tolerance = 0.25;
    r.relative = true;
  } else if (value >= 0 && value <= 1) {
    r.tolerance = 0.005;
  } else {
    r.tolerance = 0.01;
    r.relative = true;
  }
  return r;
}

const Figure* FigureSet::Find(const std::string& name) const {
  for (const Figure& f : figures)
    if (f.name == name) return &f;
  return nullptr;
}

FigureSet ReadFigureSet(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    const std::string file = JoinPath(JoinPath(path, "report"), "figures.json");
    if (!FileExists(file))
      throw IoError(path + " is a folder without report/figures.json (not a workflow's output)");
    return ReadFiguresJson(file);
  }
  if (EndsWith(path, ".yaml") || EndsWith(path, ".yml")) return ReadBaselines(path);
  return ReadFiguresJson(path);
}

const char* FigureChangeName(FigureChange c) {
  switch (c) {
    case FigureChange::kHolds:
      return "holds";
    case FigureChange::kRegressed:
      return "regressed";
    case FigureChange::kImproved:
      return "improved";
    case FigureChange::kMissing:
      return "missing";
    case FigureChange::kNew:
      return "new";
  }
  return "?";
}

std::vector<FigureComparison> CompareFigureSets(const FigureSet& old_set,
                                                const FigureSet& new_set) {
  std::vector<FigureComparison> rows;
  for (const Figure& o : old_set.figures) {
    FigureComparison c;
    c.name = o.name;
    c.old_value = o.value;
    const Figure* n = new_set.Find(o.name);
    c.rule = o.rule ? *o.rule : (n && n->rule) ? *n->rule : DefaultFigureRule(o.name, o.value);
    if (!n) {
      c.change = FigureChange::kMissing;
    } else {
      c.new_value = n->value;
      // A move in the better direction is a gain; past the tolerance either way it counts.
      const double gain = (n->value - o.value) * (c.rule.higher_is_better ? 1 : -1);
      // A move of exactly the tolerance holds, whatever the rounding of the two decimals.
      const double allowed = c.rule.Allowed(o.value) + 1e-12 * std::max(1.0, std::fabs(o.value));
      c.change = gain < -allowed  ? FigureChange::kRegressed
                 : gain > allowed ? FigureChange::kImproved
                                  : FigureChange::kHolds;
    }
    rows.push_back(std::move(c));
  }
  for (const Figure& n : new_set.figures) {
    if (old_set.Find(n.name)) continue;
    FigureComparison c;
    c.name = n.name;
    c.new_value = n.value;
    c.rule = n.rule ? *n.rule : DefaultFigureRule(n.name, n.value);
    c.change = FigureChange::kNew;
    rows.push_back(std::move(c));
  }
  return rows;
}

namespace {

std::map<FigureChange, int> Counts(const std::vector<FigureComparison>& rows) {
  std::map<FigureChange, int> n;
  for (const FigureComparison& r : rows) ++n[r.change];
  return n;
}

std::string ToleranceText(const FigureRule& r) {
  return r.relative ? Number(100 * r.tolerance) + " %" : Number(r.tolerance);
}

}  // namespace

Json FigureComparisonToJson(const FigureSet& old_set, const FigureSet& new_set,
                            const std::vector<FigureComparison>& rows) {
  Json j = JsonHeader("figure-comparison", 1);
  j["old"] = {{"path", old_set.path}, {"hsm_versions", old_set.versions}};
  j["new"] = {{"path", new_set.path}, {"hsm_versions", new_set.versions}};
  const auto n = Counts(rows);
  Json counts = Json::object();
  for (FigureChange c : {FigureChange::kHolds, FigureChange::kRegressed, FigureChange::kImproved,
                         FigureChange::kMissing, FigureChange::kNew})
    counts[FigureChangeName(c)] = n.count(c) ? n.at(c) : 0;
  j["counts"] = counts;
  Json figures = Json::array();
  for (const FigureComparison& r : rows) {
    Json f = {{"name", r.name},
              {"change", FigureChangeName(r.change)},
              {"better", r.rule.higher_is_better ? "higher" : "lower"},
              {"tolerance", r.rule.tolerance},
              {"relative", r.rule.relative}};
    f["old"] = r.old_value ? Json(*r.old_value) : Json(nullptr);
    f["new"] = r.new_value ? Json(*r.new_value) : Json(nullptr);
    figures.push_back(std::move(f));
  }
  j["figures"] = std::move(figures);
  return j;
}

std::string FigureComparisonToText(const FigureSet& old_set, const FigureSet& new_set,
                                   const std::vector<FigureComparison>& rows, bool all) {
  auto n = Counts(rows);
  const int compared =
      static_cast<int>(rows.size()) - n[FigureChange::kMissing] - n[FigureChange::kNew];
  std::string out = new_set.path + " against " + old_set.path + ": " + std::to_string(compared) +
                    " figures compared, " + std::to_string(n[FigureChange::kRegressed]) +
                    " regressed, " + std::to_string(n[FigureChange::kImproved]) + " improved, " +
                    std::to_string(n[FigureChange::kMissing]) + " missing, " +
                    std::to_string(n[FigureChange::kNew]) + " new\n";
  std::vector<std::vector<std::string>> table;
  // Regressed and missing first: what a reader of a nightly summary looks for.
  for (FigureChange c : {FigureChange::kRegressed, FigureChange::kMissing, FigureChange::kImproved,
                         FigureChange::kNew, FigureChange::kHolds}) {
    if (c == FigureChange::kHolds && !all) continue;
    for (const FigureComparison& r : rows) {
      if (r.change != c) continue;
      const std::string delta = r.old_value && r.new_value
                                    ? internal::Concat(*r.new_value >= *r.old_value ? "+" : "",
                                                       Fixed(*r.new_value - *r.old_value, 4))
                                    : "";
      table.push_back({r.name, r.old_value ? Fixed(*r.old_value, 4) : "-",
                       r.new_value ? Fixed(*r.new_value, 4) : "-", delta,
                       internal::Concat(ToleranceText(r.rule),
                                        r.rule.higher_is_better ? " (higher)" : " (lower)"),
                       FigureChangeName(c)});
    }
  }
  if (!table.empty())
    out += internal::Concat(
        "\n", MarkdownTable({"figure", "old", "new", "change", "tolerance (better)", ""}, table));
  return out;
}

std::string BaselinesYaml(const FigureSet& new_set, const std::vector<FigureComparison>& rows) {
  std::map<std::string, const FigureComparison*> by_name;
  for (const FigureComparison& r : rows) by_name[r.name] = &r;
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "figures" << YAML::Value << YAML::BeginMap;
  for (const Figure& f : new_set.figures) {
    const auto it = by_name.find(f.name);
    const FigureRule rule = it != by_name.end() ? it->second->rule
                            : f.rule            ? *f.rule
                                                : DefaultFigureRule(f.name, f.value);
    y << YAML::Key << f.name << YAML::Value << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "value" << YAML::Value << Number(f.value);
    y << YAML::Key << (rule.relative ? "relative_tolerance" : "tolerance") << YAML::Value
      << Number(rule.tolerance);
    y << YAML::Key << "better" << YAML::Value << (rule.higher_is_better ? "higher" : "lower");
    y << YAML::EndMap;
  }
  y << YAML::EndMap << YAML::EndMap;
  std::string versions;
  for (const std::string& v : new_set.versions) versions += (versions.empty() ? "" : ", ") + v;
  return "# hsm baselines: the figures of " + new_set.path +
         (versions.empty() ? "" : " (hsm " + versions + ")") +
         ", written by `hsm eval compare --bless`;\n"
         "# each figure with the tolerance it may move by, in its worse direction, before it "
         "counts as regressed.\n" +
         y.c_str() + "\n";
}

}  // namespace hsm::eval
