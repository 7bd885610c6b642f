#include "hsm/pipeline/train_skeleton.h"

#include <chrono>
#include <cstdio>
#include <optional>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/eval/report.h"
#include "hsm/eval/skeleton_eval.h"
#include "hsm/learn/svm.h"
#include "hsm/pipeline/skeleton_config.h"
#include "hsm/viz/render.h"

namespace hsm::pipeline {

namespace {

// The feature tables to train on: NAME=PATH, or PATH named after its folder.
std::vector<eval::SkeletonSet> ReadSets(const std::vector<std::string>& features,
                                        const std::vector<std::string>& mappings) {
  HSM_CHECK(mappings.size() == 1 || mappings.size() == features.size(), UsageError, "give one ",
            "--mapping for every feature table, or one for all (", features.size(), " tables, ",
            mappings.size(), " mappings)");
  std::vector<eval::SkeletonSet> sets;
  for (size_t i = 0; i < features.size(); ++i) {
    eval::SkeletonSet s;
    const NamedPath np = ParseNamedPath(features[i]);
    s.name = np.name;
    s.table = perception::ReadFeatureTable(np.path);
    s.mapping = mappings[mappings.size() == 1 ? 0 : i];
    sets.push_back(std::move(s));
  }
  return sets;
}

std::string Short(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Each feature's distribution per data set: a picture per feature (feature-shift/<name>.png),
// and a table, the most shifted feature first.
void WriteFeatureShifts(const perception::FeatureTable& table, const eval::SkeletonLabelling& lab,
                        const learn::SkeletonTrainOptions& o, double r_split_mm,
                        const std::string& out, Json* report, std::string* md) {
  const eval::FeatureShifts fs =
      eval::FeatureShiftsBySet(table, lab, o.feature_set, r_split_mm, o.window_s);
  const std::string dir = JoinPath(out, "feature-shift");
  MakeDirs(dir);
  std::vector<const eval::FeatureShift*> order;
  for (const auto& x : fs.features) order.push_back(&x);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto* a, const auto* b) { return a->ks > b->ks; });
  std::vector<std::string> header = {"feature"};
  header.insert(header.end(), fs.sets.begin(), fs.sets.end());
  header.insert(header.end(), {"KS", "furthest apart", "KS within classes"});
  std::vector<std::vector<std::string>> rows;
  Json j = Json::array();
  for (const eval::FeatureShift* x : order) {
    viz::RenderDistributions(x->values, fs.sets, x->feature + " by data set", x->feature,
                             JoinPath(dir, x->feature + ".png"));
    std::vector<std::string> row = {"[" + x->feature + "](feature-shift/" + x->feature + ".png)"};
    Json sets = Json::object();
    for (size_t k = 0; k < fs.sets.size(); ++k) {
      row.push_back(Short(x->per_set[k].mean) + " ± " + Short(x->per_set[k].std));
      sets[fs.sets[k]] = {
          {"n", x->per_set[k].n}, {"mean", x->per_set[k].mean}, {"std", x->per_set[k].std}};
    }
    row.push_back(eval::Fixed(x->ks, 3));
    row.push_back(x->pair);
    row.push_back(x->ks_within_class >= 0 ? eval::Fixed(x->ks_within_class, 3) : "-");
    rows.push_back(std::move(row));
    j.push_back({{"feature", x->feature},
                 {"ks", x->ks},
                 {"pair", x->pair},
                 {"ks_within_class", x->ks_within_class},
                 {"sets", sets}});
  }
  (*report)["feature_shift"] = j;
  *md += "## Features by data set\n\nEach feature of the `" +
         std::string(perception::FeatureSetName(o.feature_set)) +
         "` set over each data set's labelled frames (mean ± standard deviation; the picture "
         "overlays the sets' histograms) and the largest two-sample Kolmogorov-Smirnov distance "
         "between two sets (0: the same distribution, 1: no overlap), the most shifted first; "
         "within classes: the same distance between the sets within each class that two sets "
         "have (at least 20 frames each), averaged over those classes, i.e. what differs for "
         "the same label rather than because the sets' class mixes differ.\n\n" +
         eval::MarkdownTable(header, rows) + "\n";
}

}  // namespace

void RunTrainSkeleton(const TrainSkeletonOptions& f) {
  SetQuiet(f.run.quiet);
  const auto start = std::chrono::steady_clock::now();
  HSM_CHECK(!f.features.empty(), UsageError, "give a feature table");
  HSM_CHECK(f.activities != !f.mapping.empty(), UsageError,
            "give either --mapping FILE (activities -> contexts) or --activities (the data "
            "set's own activity labels)");
  const bool several = f.features.size() > 1;
  HSM_CHECK(!several || !f.activities, UsageError,
            "several feature tables need --mapping onto shared classes, not --activities");
  HSM_CHECK(several || f.mapping.size() <= 1, UsageError, "one feature table takes one --mapping");
  const Config cfg = LoadConfig(f.run);
  SkeletonConfig sc = ReadSkeletonConfig(cfg);
  cfg.Finish();
  learn::SkeletonTrainOptions& o = sc.train;
  if (!f.feature_set.empty()) o.feature_set = perception::ParseFeatureSet(f.feature_set);
  if (!f.models.empty()) o.models = f.models;
  if (f.c > 0 || f.gamma > 0) {
    HSM_CHECK(f.c > 0 && f.gamma > 0, UsageError, "--c and --gamma go together");
    o.c = f.c;
    o.gamma = f.gamma;
  }
  if (f.frame_stride > 0) o.frame_stride = f.frame_stride;
  if (f.no_calibration) o.calibrate = false;
  CheckAsUsage([&] { o.Check(); });
  const std::vector<std::string> protocols = ParseProtocols(f.protocol, several);

  auto t_read = std::chrono::steady_clock::now();
  const std::string mapping = f.mapping.empty() ? std::string() : f.mapping.front();
  perception::FeatureTable table;
  eval::SkeletonLabelling lab;
  Json sets_json = Json::array();
  if (several) {
    const std::vector<eval::SkeletonSet> sets = ReadSets(f.features, f.mapping);
    for (const auto& s : sets)
      sets_json.push_back(
          {{"name", s.name}, {"sequences", s.table.sequences.size()}, {"mapping", s.mapping}});
    eval::CombinedSkeletonSets c = eval::CombineSkeletonSets(sets);
    table = std::move(c.table);
    lab = std::move(c.labelling);
  } else {
    table = perception::ReadFeatureTable(f.features.front());
    lab = eval::LabelFrames(table, mapping);
  }
  const double read_s = SecondsSince(t_read);
  LogInfo(internal::Concat(table.rows.size(), " frames, ", lab.frames.rows.size(), " labelled (",
                           lab.counts["invalid"].get<long>(), " invalid, ",
                           lab.counts["excluded_by_mapping"].get<long>(),
                           " excluded by the mapping), ", lab.labels.size(), " classes"));
  MakeDirs(f.run.out);
  const double r_split = sc.features.r_split_mm;
  const std::string features_text = Joined(f.features);
  const std::string title = f.title.empty() ? features_text : f.title;

  Json report = JsonHeader("skeleton-report", 1);
  report["features"] = several ? Json(f.features) : Json(f.features.front());
  report["mapping"] = f.mapping.empty() ? Json("activities")
                      : several         ? Json(f.mapping)
                                        : Json(mapping);
  if (several) report["data_sets"] = sets_json;
  report["labels"] = lab.labels.names();
  report["counts"] = lab.counts;
  report["options"] = o.ToJson();
  report["seed"] = f.run.seed;
  Json timing = {{"read_s", read_s}};
  std::string md = "# Skeleton context classifier: " + title + "\n\n";
  const std::string classes = f.mapping.empty() ? std::string("the activity labels")
                                                : internal::Concat("`", Joined(f.mapping), "`");
  md += "Features `" + features_text + "`, classes from " + classes + ", feature set " +
        std::string(perception::FeatureSetName(o.feature_set)) +
        (perception::IsPerFrame(o.feature_set) ? std::string()
                                               : internal::Concat(" (window ", o.window_s, " s)")) +
        ", models " + o.models + ", frame stride " +
        (o.frame_stride > 0
             ? std::to_string(o.frame_stride)
             : "auto (at most " + std::to_string(o.auto_max_train_frames) + " training frames)") +
        ", seed " + std::to_string(f.run.seed) + ".\n\n";
  md += "Frames: " + lab.counts.dump() + "\n\n";
  RunAndReportProtocols(
      protocols,
      [&](const std::string& p, const std::function<void(int, int)>& fold_progress) {
        return eval::RunSkeletonProtocol(table, lab, p, o, r_split, f.run.seed, f.run.threads,
                                         sc.classify.window_s, fold_progress);
      },
      lab.labels, title, f.run.out, &report, &timing, &md);

  if (several) WriteFeatureShifts(table, lab, o, r_split, f.run.out, &report, &md);

  // The final model, on every labelled frame.
  const auto t_train = std::chrono::steady_clock::now();
  const learn::LabelledFrames train =
      lab.frames.Strided(table, o.StrideFor(lab.frames.rows.size()));
  LogInfo(internal::Concat("training the final model on ", train.rows.size(), " frames"));
  const learn::SkeletonClassifier model = learn::SkeletonClassifier::Train(
      table, train, lab.labels, o, r_split, f.run.seed, f.run.threads);
  timing["final_model_s"] = SecondsSince(t_train);
  const std::string model_path = JoinPath(f.run.out, "model.json");
  WriteJsonFile(model_path, model.ToJson(), false);
  report["model"] = model.Summary();
  md += "## Final model\n\nTrained on " + std::to_string(train.rows.size()) +
        " frames of every person: `model.json`.\n\n```\n" + model.Summary().dump(1) + "\n```\n";

  if (!f.export_libsvm.empty()) {
    // The joint model's training data as libsvm sees it (standardised), for svm-train.
    learn::Matrix x(static_cast<int>(train.rows.size()), perception::FeatureDim(o.feature_set));
    for (size_t i = 0; i < train.rows.size(); ++i)
      perception::TableFeatureVector(table, train.rows[i], o.feature_set, r_split, o.window_s,
                                     x.Row(static_cast<int>(i)));
    learn::Standardizer::Fit(x).Transform(&x);
    learn::WriteLibsvmProblem(f.export_libsvm, x, train.y);
    LogInfo("wrote the joint model's scaled training data to " + f.export_libsvm);
  }
  WriteTrainingReport(f.run.out, report, md, &timing,
                      {{"skeleton_train", o.ToJson()},
                       {"skeleton_features", sc.features.ToJson()},
                       {"features", several ? Json(f.features) : Json(f.features.front())},
                       {"mapping", several ? Json(f.mapping) : Json(mapping)},
                       {"protocol", f.protocol},
                       {"seed", f.run.seed}},
                      model_path, start);
}

}  // namespace hsm::pipeline
