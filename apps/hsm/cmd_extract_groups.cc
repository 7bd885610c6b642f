// hsm extract groups: human-human / human-object evidence (thesis eq. 2.12, 2.14, 2.15) and
// conversational groups from F-formation data sets or hsm observation logs.
#include <chrono>
#include <filesystem>

#include "common.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/eval/group_extract.h"
#include "hsm/eval/report.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/io/csv.h"

namespace hsm::app {
namespace {

struct ExtractGroupsFlags {
  CommonFlags common;
  std::vector<std::string> inputs;
  std::string map_yaml, objects, alone_label, group_label, method;
  double unit_m = 0.01, fps = 1.0;
};

bool IsLog(const std::string& path) {
  return std::filesystem::is_regular_file(path) &&
         std::filesystem::path(path).extension() == ".jsonl";
}

void RunExtractGroups(const ExtractGroupsFlags& f) {
  SetQuiet(f.common.quiet);
  const Config cfg = LoadConfig(f.common);
  eval::GroupExtractOptions o;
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
  try {
    o.Check(labels);
    read.Check();
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  std::vector<perception::SceneObject> objects;
  if (!f.objects.empty()) objects = eval::LoadSceneObjects(f.objects, table);
  std::optional<grid::OccupancyGrid> occ;
  if (!f.map_yaml.empty()) occ = grid::LoadOccupancyGrid(f.map_yaml);
  const std::string& out = f.common.out;
  MakeDirs(out);
  const auto start = std::chrono::steady_clock::now();

  std::vector<std::vector<std::string>> rows;
  Json summary = JsonHeader("groups-extract", 1);
  Json seqs = Json::array();
  std::vector<std::vector<std::string>> md_rows;
  eval::GroupScore all;
  long people = 0, frames = 0, inexact = 0, log_people = 0;
  for (const std::string& in : f.inputs) {
    if (IsLog(in)) {
      const std::string stem = std::filesystem::path(in).stem().string();
      const std::string dst = JoinPath(out, stem + ".evidence.jsonl");
      log_people +=
          eval::AddEvidenceToLog(in, dst, labels, occ ? &*occ : nullptr, objects, o.evidence);
      LogInfo(internal::Concat(in, " -> ", dst));
      continue;
    }
    HSM_CHECK(f.map_yaml.empty() && objects.empty(), UsageError,
              "--map and --objects apply to observation logs (.jsonl), not to group data sets");
    const std::vector<io::GroupSequence> list = io::LoadGroupSequences(in, read);
    Progress bar("extract groups " + in, static_cast<long long>(list.size()));
    long long done = 0;
    for (const io::GroupSequence& seq : list) {
      const eval::GroupExtractSummary s =
          eval::ExtractGroupSequence(seq, labels, o, JoinPath(out, seq.name), &rows);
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
  if (!rows.empty()) {
    io::WriteCsv(JoinPath(out, "people.csv"), eval::PeopleCsvHeader(o.evidence), rows);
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

}  // namespace

void RegisterExtractGroups(CLI::App* extract) {
  static ExtractGroupsFlags flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      extract, "groups",
      "Human-human (and human-object) evidence of every person, and conversational groups.\n"
      "For each person of each frame, over the people (and objects) of their nearby region\n"
      "(human_evidence.nearby_radius_m; line of sight through --map when given): H.mprox, the\n"
      "mean proximity (thesis eq. 2.14), H.ord, the orderliness C(N, 2) / N_line with N_line the\n"
      "minimum line cover (eq. 2.15), and with --objects L.<class> (eq. 2.12).\n\n"
      "Inputs: F-formation data sets (a folder with features.txt / groundtruth.txt, or a root\n"
      "such as $HSM_DATA/groups holding several; positions in --unit-m metres per unit), or hsm\n"
      "observation logs (*.jsonl: the people of every pose record get the evidence terms).\n"
      "Outputs in --out, per data-set sequence <name>/: evidence.jsonl (a pose record per frame:\n"
      "an overhead camera seeing everyone; each person's truth is 'social' in an annotated group,\n"
      "--alone-label otherwise), scene.yaml/.pgm (free space: hsm map-replay --map), groups.jsonl\n"
      "(detected and annotated groups per frame); people.csv (one row per person and frame:\n"
      "evidence, detected group, truth social/alone: hsm fit-logistic input), summary.md/.json\n"
      "(detection precision / recall / F1 at T = 2/3 and 1). Logs: <out>/<stem>.evidence.jsonl\n"
      "and, with --objects, objects-logistic.json (the Table 2-1 prior model).\n\n"
      "Examples:\n"
      "  hsm extract groups $HSM_DATA/groups --out out/groups\n"
      "  hsm map-replay --log out/groups/coffeebreak/seq1/evidence.jsonl \\\n"
      "      --map out/groups/coffeebreak/seq1/scene.yaml --cell-size 0.5 --out out/cb1-map\n"
      "  hsm extract groups observations.jsonl --map office.yaml --objects objects.yaml "
      "--out out/ev");
  AddCommonFlags(c, &f->common, "out/extract-groups", kConfigFlag);
  c->add_option("inputs", f->inputs, "group data set folder(s) and/or observation logs (.jsonl)")
      ->required()
      ->check(CLI::ExistingPath);
  c->add_option("--unit-m", f->unit_m, "metres per position unit of the data sets")
      ->capture_default_str();
  c->add_option("--fps", f->fps, "frame numbers per second (record t = frame / fps)")
      ->capture_default_str();
  c->add_option("--method", f->method, "group detector: ospace (default) or proximity");
  c->add_option("--group-label", f->group_label,
                "truth of people in an annotated group (default social)");
  c->add_option("--alone-label", f->alone_label,
                "truth of people of an annotated frame in no group (default: none)");
  c->add_option("--map", f->map_yaml, "occupancy map for line of sight (logs)")
      ->check(CLI::ExistingFile);
  c->add_option("--objects", f->objects,
                "YAML objects: [{class, x, y, theta?}] of the scene (logs): adds L.<class>")
      ->check(CLI::ExistingFile);
  c->callback([f] { RunExtractGroups(*f); });
}

}  // namespace hsm::app
