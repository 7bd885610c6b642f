#include "hsm/pipeline/extract_groups.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "hsm/core/config.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/eval/report.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/io/csv.h"
#include "hsm/io/observation_log.h"

namespace hsm::pipeline {

namespace {

// As printf's "%.9g" (std::to_chars' general format is specified to match it), faster.
std::string Num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9);
  return std::string(buf, r.ptr);
}

std::vector<perception::ScenePerson> SceneOf(const io::GroupFrame& f) {
  std::vector<perception::ScenePerson> people;
  for (const auto& p : f.people)
    people.push_back({std::to_string(p.id), p.x_m, p.y_m, p.theta_rad});
  return people;
}

// Replaces (or adds) the value term `source` of a person.
void SetValue(std::vector<io::EvidenceTerm>* terms, const std::string& source, double v) {
  for (auto& t : *terms)
    if (t.source == source) {
      t.dist.reset();
      t.value = v;
      return;
    }
  terms->push_back({source, std::nullopt, v});
}

std::vector<io::EvidenceTerm> Terms(const perception::PersonEvidence& e,
                                    const perception::HumanEvidenceOptions& o,
                                    std::vector<io::EvidenceTerm> terms = {}) {
  SetValue(&terms, o.mprox_source, e.mprox);
  SetValue(&terms, o.ord_source, e.ord);
  SetValue(&terms, o.maxprox_source, e.max_prox);
  for (const auto& [cls, v] : e.objects) SetValue(&terms, o.object_source_prefix + cls, v);
  return terms;
}

// Size of the detected group holding `id` (1 when alone).
int DetectedSize(const perception::Groups& g, int id) {
  for (const auto& members : g)
    if (std::find(members.begin(), members.end(), id) != members.end())
      return static_cast<int>(members.size());
  return 1;
}

}  // namespace

void GroupExtractOptions::Check(const LabelSet& labels) const {
  evidence.Check();
  detection.Check();
  HSM_CHECK(std::isfinite(fps) && fps > 0, ConfigError, "fps must be > 0 (got ", fps, ")");
  HSM_CHECK(group_label.empty() || labels.Find(group_label), ConfigError, "group label '",
            group_label, "' is not in the label set");
  HSM_CHECK(alone_label.empty() || labels.Find(alone_label), ConfigError, "alone label '",
            alone_label, "' is not in the label set");
  HSM_CHECK(std::isfinite(map_resolution_m) && map_resolution_m > 0, ConfigError,
            "map_resolution_m must be > 0 (got ", map_resolution_m, ")");
  HSM_CHECK(std::isfinite(map_margin_m) && map_margin_m >= 0, ConfigError,
            "map_margin_m must be >= 0 (got ", map_margin_m, ")");
}

Json GroupExtractOptions::ToJson() const {
  return {{"human_evidence", evidence.ToJson()},
          {"group_detection", detection.ToJson()},
          {"fps", fps},
          {"group_label", group_label},
          {"alone_label", alone_label},
          {"map_resolution_m", map_resolution_m},
          {"map_margin_m", map_margin_m}};
}

std::vector<std::string> PeopleCsvHeader(const perception::HumanEvidenceOptions& o) {
  return {"sequence",
          "set",
          "t",
          "id",
          "x_m",
          "y_m",
          "theta_rad",
          "nearby",
          "lines",
          "exact",
          o.mprox_source,
          o.ord_source,
          o.maxprox_source,
          "detected_size",
          "detected_group",
          "truth"};
}

GroupExtractSummary ExtractGroupSequence(const io::GroupSequence& seq, const LabelSet& labels,
                                         const GroupExtractOptions& o, const std::string& dir,
                                         io::CsvWriter* people) {
  o.Check(labels);
  MakeDirs(dir);
  GroupExtractSummary s;
  s.sequence = seq.name;
  const std::string set = seq.name.substr(0, seq.name.find('/'));
  // The scene: the people's extent over the sequence, plus a margin.
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& f : seq.frames)
    for (const auto& p : f.people) {
      x0 = std::min(x0, p.x_m);
      x1 = std::max(x1, p.x_m);
      y0 = std::min(y0, p.y_m);
      y1 = std::max(y1, p.y_m);
    }
  if (!(x1 >= x0)) x0 = x1 = y0 = y1 = 0;  // nobody at all
  x0 -= o.map_margin_m;
  y0 -= o.map_margin_m;
  x1 += o.map_margin_m;
  y1 += o.map_margin_m;
  const int w = std::max(1, static_cast<int>(std::ceil((x1 - x0) / o.map_resolution_m)));
  const int h = std::max(1, static_cast<int>(std::ceil((y1 - y0) / o.map_resolution_m)));
  const grid::OccupancyGrid scene(
      w, h, o.map_resolution_m, {x0, y0, 0},
      std::vector<int8_t>(static_cast<size_t>(w) * h, grid::OccupancyGrid::kFree));
  grid::SaveOccupancyGrid(scene, JoinPath(dir, "scene.yaml"));
  const geometry::Pose2 camera{x0 + 0.5 * w * o.map_resolution_m, y0 + 0.5 * h * o.map_resolution_m,
                               0};
  const double range = 0.5 * std::hypot(w, h) * o.map_resolution_m + 1.0;

  io::ObservationLogWriter log(JoinPath(dir, "evidence.jsonl"), labels);
  AtomicFileWriter groups_jsonl(JoinPath(dir, "groups.jsonl"));
  perception::GroupSequenceDetector detector(o.detection);  // with the temporal prior
  std::vector<perception::PersonEvidence> ev;
  std::vector<std::vector<std::string>> cells;  // per person: id, x, y, theta, ..., max_prox
  const io::GroupFrame* last = nullptr;         // the frame `ev` was computed on
  // The last frame's record, groups and their JSON, reused while they repeat.
  io::Observation obs;
  obs.robot = "overhead";
  obs.pose = camera;
  obs.fov_rad = 2 * M_PI;
  obs.range_m = range;
  bool obs_current = false;  // obs.people hold this frame's people and no truth
  perception::Groups last_detected;
  std::string detected_json = "[]";
  auto group_of = [](const perception::Groups& g, int id) {
    for (size_t i = 0; i < g.size(); ++i)
      if (std::find(g[i].begin(), g[i].end(), id) != g[i].end()) return static_cast<int>(i);
    return -1;
  };
  for (const io::GroupFrame& f : seq.frames) {
    ++s.frames;
    s.people += static_cast<long>(f.people.size());
    // The evidence depends on the people alone: a frame repeating the last one's keeps it.
    if (!last || !perception::SamePeople(f.people, last->people)) {
      ev = perception::ComputeHumanEvidence(SceneOf(f), {}, nullptr, o.evidence);
      last = &f;
      obs_current = false;
      if (people) {  // people.csv's cells that depend on the people alone, formatted once
        cells.clear();
        for (size_t i = 0; i < f.people.size(); ++i) {
          const io::GroupPerson& p = f.people[i];
          cells.push_back({std::to_string(p.id), Num(p.x_m), Num(p.y_m), Num(p.theta_rad),
                           std::to_string(ev[i].nearby), std::to_string(ev[i].lines),
                           ev[i].exact ? "1" : "0", Num(ev[i].mprox), Num(ev[i].ord),
                           Num(ev[i].max_prox)});
        }
      }
    }
    const perception::Groups& detected = detector.Next(f.people);
    if (detected != last_detected) {
      last_detected = detected;
      detected_json = Json(detected).dump();
    }
    if (f.annotated) {
      ++s.annotated_frames;
      s.detection += eval::ScoreFrame(detected, f.groups);
    }
    for (size_t i = 0; i < f.people.size(); ++i)
      if (!ev[i].exact) ++s.inexact_covers;
    obs.t = static_cast<double>(f.t) / o.fps;
    if (!obs_current || f.annotated) {
      obs.people.clear();
      for (size_t i = 0; i < f.people.size(); ++i) {
        const io::GroupPerson& p = f.people[i];
        io::PersonObservation po;
        po.id = "p" + std::to_string(p.id);
        po.x = p.x_m;
        po.y = p.y_m;
        po.theta = p.theta_rad;
        po.evidence = Terms(ev[i], o.evidence);
        if (f.annotated) {
          const std::string& t = group_of(f.groups, p.id) >= 0 ? o.group_label : o.alone_label;
          if (!t.empty()) po.truth = t;
        }
        obs.people.push_back(std::move(po));
      }
      obs_current = !f.annotated;
    }
    if (people) {
      const std::string t = std::to_string(f.t);
      for (size_t i = 0; i < f.people.size(); ++i) {
        const int id = f.people[i].id;
        people->Field(seq.name);
        people->Field(set);
        people->Field(t);
        for (const std::string& c : cells[i]) people->Field(c);
        people->Field(std::to_string(DetectedSize(detected, id)));
        people->Field(std::to_string(group_of(detected, id)));
        people->Field(f.annotated ? (group_of(f.groups, id) >= 0 ? "social" : "alone") : "");
        people->EndRow();
      }
    }
    log.Write(obs);
    // As Json {"detected", "t", "truth"} dumps it (keys sorted).
    std::string line = "{\"detected\":" + detected_json + ",\"t\":" + std::to_string(f.t);
    if (f.annotated) line += ",\"truth\":" + Json(f.groups).dump();
    line += "}\n";
    groups_jsonl.Write(line);
  }
  log.Close();
  groups_jsonl.Close();
  return s;
}

long AddEvidenceToLog(const std::string& in_path, const std::string& out_path,
                      const LabelSet& labels, const grid::OccupancyGrid* occupancy,
                      const std::vector<perception::SceneObject>& objects,
                      const perception::HumanEvidenceOptions& o) {
  io::ObservationLogReader reader(in_path, labels);
  io::ObservationLogWriter writer(out_path, labels);
  io::Observation obs;
  long given = 0;
  while (reader.Next(&obs)) {
    if (!obs.people.empty()) {
      std::vector<perception::ScenePerson> people;
      for (const auto& p : obs.people) people.push_back({p.id, p.x, p.y, p.theta});
      std::vector<perception::PersonEvidence> ev;
      std::vector<std::vector<std::string>> cells;  // per person: id, x, y, theta, ..., max_prox
      try {
        ev = perception::ComputeHumanEvidence(people, objects, occupancy, o);
      } catch (const DataError& e) {
        throw DataError(in_path + ":" + std::to_string(obs.line) + ": " + e.what());
      }
      for (size_t i = 0; i < obs.people.size(); ++i)
        obs.people[i].evidence = Terms(ev[i], o, std::move(obs.people[i].evidence));
      given += static_cast<long>(obs.people.size());
    }
    writer.Write(obs);
  }
  writer.Close();
  return given;
}

namespace {

// Two sightings of one class closer than this are one object (two monitors side by side stand
// 0.5 m apart or more).
constexpr double kSameObjectM = 0.25;

// objects.jsonl of hsm extract objects: every record with a class and a map frame.
std::vector<perception::SceneObject> LoadDetectedObjects(
    const std::string& path, const perception::ObjectContextTable& table) {
  std::vector<perception::SceneObject> out;
  std::vector<long> sightings;  // per object of out
  std::map<std::string, long> unknown;
  long unclassified = 0, line_no = 0;
  std::istringstream in(ReadTextFile(path));
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::string where = internal::Concat(path, ":", line_no, ": ");
    const Json r = ParseJsonLine(line, where);
    HSM_CHECK(r.is_object() && r.contains("class"), DataError, where,
              "not a record of hsm extract objects (no \"class\")");
    if (r["class"].is_null()) {
      ++unclassified;
      continue;
    }
    HSM_CHECK(r.contains("map") && r["map"].contains("centroid"), DataError, where,
              "the object has no map-frame position: run hsm extract objects with "
              "--camera-pose");
    const std::string detected = r["class"].get<std::string>();
    const std::optional<std::string> cls =
        table.classes.empty() ? std::optional<std::string>(detected) : table.ClassOf(detected);
    if (!cls) {
      ++unknown[detected];
      continue;
    }
    perception::SceneObject b;
    b.cls = *cls;
    const Json& c = r["map"]["centroid"];
    HSM_CHECK(c.is_array() && c.size() == 3 && c[0].is_number() && c[1].is_number(), DataError,
              where, "map.centroid must be three numbers");
    b.x = c[0].get<double>();
    b.y = c[1].get<double>();
    const auto it = table.classes.find(*cls);
    if (it != table.classes.end() && it->second.oriented) {
      // The side the camera saw faces it (objects.jsonl's map.theta).
      HSM_CHECK(r["map"].contains("theta") && r["map"]["theta"].is_number(), DataError, where,
                "a '", *cls, "' has a facing side: map.theta is needed");
      b.theta = r["map"]["theta"].get<double>();
    }
    HSM_CHECK(std::isfinite(b.x) && std::isfinite(b.y) && (!b.theta || std::isfinite(*b.theta)),
              DataError, where, "non-finite position or heading");
    // One object seen in several clouds (the frames of a sequence) counts once (eq. 2.12 sums
    // over objects): a record within kSameObjectM of an object of its class is that object,
    // placed at the mean of its sightings.
    bool seen = false;
    for (size_t k = 0; k < out.size() && !seen; ++k) {
      perception::SceneObject& o = out[k];
      if (o.cls != b.cls || std::hypot(o.x - b.x, o.y - b.y) > kSameObjectM) continue;
      const double n = static_cast<double>(++sightings[k]);
      o.x += (b.x - o.x) / n;
      o.y += (b.y - o.y) / n;
      seen = true;
    }
    if (seen) continue;
    out.push_back(std::move(b));
    sightings.push_back(1);
  }
  for (const auto& [d, n] : unknown) {
    LogWarning(internal::Concat(path, ": ", n, " object(s) of class '", d,
                                "' left out: no class of the object-context table is detected "
                                "as it (object_contexts.classes.<class>.detected_as)"));
  }
  if (unclassified > 0) {
    LogInfo(internal::Concat(path, ": ", unclassified,
                             " unclassified proposal(s) left out (hsm extract objects without "
                             "--model)"));
  }
  return out;
}

}  // namespace

std::vector<perception::SceneObject> LoadSceneObjects(const std::string& path,
                                                      const perception::ObjectContextTable& table) {
  if (std::filesystem::path(path).extension() == ".jsonl") return LoadDetectedObjects(path, table);
  const Config c = Config::LoadFile(path);
  std::vector<perception::SceneObject> out;
  int i = 0;
  for (const Config& e : c.List("objects")) {
    perception::SceneObject b;
    double theta = 0;
    HSM_CHECK(e.Get("class", &b.cls) && e.Get("x", &b.x) && e.Get("y", &b.y), ConfigError,
              c.Where("objects"), "object ", i, " needs class, x and y");
    if (e.Get("theta", &theta)) b.theta = theta;
    HSM_CHECK(std::isfinite(b.x) && std::isfinite(b.y) && std::isfinite(theta), ConfigError,
              c.Where("objects"), "object ", i, " has a non-finite position or heading");
    HSM_CHECK(table.classes.empty() || table.classes.count(b.cls), ConfigError, c.Where("objects"),
              "object ", i, ": class '", b.cls,
              "' is not in the object-context table (object_contexts.classes)");
    // Without an explicit heading, the table says whether the class has a facing side.
    const auto it = table.classes.find(b.cls);
    HSM_CHECK(b.theta || it == table.classes.end() || !it->second.oriented, ConfigError,
              c.Where("objects"), "object ", i, ": a '", b.cls,
              "' has a facing side (oriented in the table): give its theta");
    out.push_back(std::move(b));
    ++i;
  }
  c.Finish();
  return out;
}

namespace {

bool IsLog(const std::string& path) {
  return std::filesystem::is_regular_file(path) &&
         std::filesystem::path(path).extension() == ".jsonl";
}

}  // namespace

void RunExtractGroups(const ExtractGroupsOptions& f) {
  SetQuiet(f.run.quiet);
  const Config cfg = LoadConfig(f.run);
  GroupExtractOptions o;
  o.evidence = perception::ReadHumanEvidenceOptions(cfg.Child("human_evidence"));
  const perception::ObjectContextTable table =
      cfg.Has("object_contexts") ? perception::ReadObjectContextTable(cfg.Child("object_contexts"))
                                 : perception::ObjectContextTable::Thesis();
  o.detection = perception::ReadGroupDetectionOptions(cfg.Child("group_detection"));
  cfg.Finish();
  if (!f.method.empty()) o.detection.method = perception::ParseGroupMethod(f.method);
  o.fps = f.fps;
  o.alone_label = f.alone_label;
  if (!f.group_label.empty()) o.group_label = f.group_label;
  const LabelSet labels = LabelSet::OfficeContexts();
  io::GroupReadOptions read;
  read.unit_m = f.unit_m;
  CheckAsUsage([&] {
    o.Check(labels);
    read.Check();
  });
  std::vector<perception::SceneObject> objects;
  if (!f.objects.empty()) objects = LoadSceneObjects(f.objects, table);
  std::optional<grid::OccupancyGrid> occ;
  if (!f.map_yaml.empty()) occ = grid::LoadOccupancyGrid(f.map_yaml);
  const std::string& out = f.run.out;
  MakeDirs(out);
  const auto start = std::chrono::steady_clock::now();

  std::optional<io::CsvWriter> rows;  // people.csv, opened with the first group data set
  Json summary = JsonHeader("groups-extract", 1);
  Json seqs = Json::array();
  std::vector<std::vector<std::string>> md_rows;
  eval::GroupScore all;
  long people = 0, frames = 0, inexact = 0, log_people = 0;
  for (const std::string& in : f.inputs) {
    if (IsLog(in)) {
      const std::string stem = std::filesystem::path(in).stem().string();
      const std::string dst = JoinPath(out, stem + ".evidence.jsonl");
      log_people += AddEvidenceToLog(in, dst, labels, occ ? &*occ : nullptr, objects, o.evidence);
      LogInfo(internal::Concat(in, " -> ", dst));
      continue;
    }
    HSM_CHECK(f.map_yaml.empty() && objects.empty(), UsageError,
              "--map and --objects apply to observation logs (.jsonl), not to group data sets");
    const std::vector<io::GroupSequence> list = io::LoadGroupSequences(in, read);
    if (!rows) rows.emplace(JoinPath(out, "people.csv"), PeopleCsvHeader(o.evidence));
    Progress bar("extract groups " + in, static_cast<long long>(list.size()));
    long long done = 0;
    for (const io::GroupSequence& seq : list) {
      const GroupExtractSummary s =
          ExtractGroupSequence(seq, labels, o, JoinPath(out, seq.name), &*rows);
      bar.Update(++done);
      people += s.people;
      frames += s.frames;
      inexact += s.inexact_covers;
      Json j = {{"sequence", s.sequence},
                {"frames", s.frames},
                {"people", s.people},
                {"annotated_frames", s.annotated_frames},
                {"inexact_line_covers", s.inexact_covers}};
      if (s.annotated_frames > 0) {
        j["detection"] = s.detection.ToJson();
        all += s.detection;
        md_rows.push_back({s.sequence, std::to_string(s.annotated_frames),
                           eval::Fixed(s.detection.loose.Precision(), 3),
                           eval::Fixed(s.detection.loose.Recall(), 3),
                           eval::Fixed(s.detection.loose.F1(), 3),
                           eval::Fixed(s.detection.strict.F1(), 3)});
      }
      seqs.push_back(j);
    }
    bar.Finish();
  }
  if (rows && rows->rows() > 0) {
    rows->Close();
    summary["sequences"] = seqs;
    summary["pooled_detection"] = all.ToJson();
    summary["detection"] = o.detection.ToJson();
    WriteJsonFile(JoinPath(out, "summary.json"), summary);
    std::string md = "# hsm extract groups\n\nDetector: " + o.detection.Describe() +
                     "\n\nDetection against the annotated groups (F-formation metric; precision, "
                     "recall and F1 at T = 2/3, F1 at T = 1). These are in-sample figures of the "
                     "default parameters; `hsm eval groups` gives the cross-validated ones.\n\n";
    md += eval::MarkdownTable(
        {"sequence", "annotated frames", "P (2/3)", "R (2/3)", "F1 (2/3)", "F1 (T=1)"}, md_rows);
    AtomicWriteFile(JoinPath(out, "summary.md"), md);
  }
  if (!objects.empty()) {
    // The Table 2-1 prior model of the object sources, for map-replay until one is fitted.
    Json m = JsonHeader("logistic", 1);
    m["labels"] = labels.names();
    m["sources"] = table.ToLogistic(labels, o.evidence.object_source_prefix).ToJson();
    WriteJsonFile(JoinPath(out, "objects-logistic.json"), m);
  }
  WriteProvenance(out, {{"extract_groups", o.ToJson()},
                        {"inputs", f.inputs},
                        {"unit_m", f.unit_m},
                        {"map", f.map_yaml},
                        {"objects", f.objects}});
  const double secs = SecondsSince(start);
  if (frames > 0)
    LogInfo(internal::Concat(frames, " frames, ", people, " people (", inexact,
                             " line covers not proven minimal) in ", secs, " s; detection F1 ",
                             all.loose.F1(), " (T=2/3), ", all.strict.F1(), " (T=1) -> ",
                             JoinPath(out, "people.csv")));
  if (log_people > 0) LogInfo(internal::Concat(log_people, " people given evidence in logs"));
}

}  // namespace hsm::pipeline
