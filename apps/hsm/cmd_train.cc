// hsm train skeleton: the RBF-SVM skeleton context classifier (thesis §4.1.2.4), evaluated
// leave-one-person-out and/or leave-frames-out, and a final model trained on every person.
#include <chrono>
#include <cstdio>
#include <optional>

#include "common.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/eval/render.h"
#include "hsm/eval/skeleton_config.h"
#include "hsm/eval/skeleton_eval.h"
#include "hsm/learn/svm.h"

namespace hsm::app {
namespace {

struct TrainSkeletonFlags {
  CommonFlags common;
  std::string features;
  std::string mapping;
  bool activities = false;
  std::string protocol = "lopo";
  std::string feature_set;
  std::string models;
  double c = 0, gamma = 0;
  int frame_stride = 0;
  bool no_calibration = false;
  std::string export_libsvm;
  std::string title;
};

void RunTrainSkeleton(const TrainSkeletonFlags& f) {
  SetQuiet(f.common.quiet);
  const auto start = std::chrono::steady_clock::now();
  HSM_CHECK(f.activities != !f.mapping.empty(), UsageError,
            "give either --mapping FILE (activities -> contexts) or --activities (the data "
            "set's own activity labels)");
  const Config cfg = LoadConfig(f.common);
  eval::SkeletonConfig sc = eval::ReadSkeletonConfig(cfg);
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
  try {
    o.Check();
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  std::vector<std::string> protocols;
  if (f.protocol == "all") {
    protocols = {"lopo", "lfo"};
  } else if (f.protocol != "none") {
    HSM_CHECK(f.protocol == "lopo" || f.protocol == "lfo", UsageError,
              "--protocol must be lopo, lfo, all or none (got '", f.protocol, "')");
    protocols = {f.protocol};
  }

  auto t_read = std::chrono::steady_clock::now();
  const perception::FeatureTable table = perception::ReadFeatureTable(f.features);
  const eval::SkeletonLabelling lab = eval::LabelFrames(table, f.mapping);
  const double read_s = SecondsSince(t_read);
  LogInfo(internal::Concat(table.rows.size(), " frames, ", lab.frames.rows.size(), " labelled (",
                           lab.counts["invalid"].get<long>(), " invalid, ",
                           lab.counts["excluded_by_mapping"].get<long>(),
                           " excluded by the mapping), ", lab.labels.size(), " classes"));
  MakeDirs(f.common.out);
  const double r_split = sc.features.r_split_mm;
  const std::string title = f.title.empty() ? f.features : f.title;

  Json report = JsonHeader("skeleton-report", 1);
  report["features"] = f.features;
  report["mapping"] = f.mapping.empty() ? Json("activities") : Json(f.mapping);
  report["labels"] = lab.labels.names();
  report["counts"] = lab.counts;
  report["options"] = o.ToJson();
  report["seed"] = f.common.seed;
  Json timing = {{"read_s", read_s}};
  std::string md = "# Skeleton context classifier: " + title + "\n\n";
  md += "Features `" + f.features + "`, classes from " +
        (f.mapping.empty() ? std::string("the activity labels") : "`" + f.mapping + "`") +
        ", feature set " + std::string(perception::FeatureSetName(o.feature_set)) +
        (perception::IsPerFrame(o.feature_set) ? std::string()
                                               : internal::Concat(" (window ", o.window_s, " s)")) +
        ", models " + o.models + ", frame stride " +
        (o.frame_stride > 0
             ? std::to_string(o.frame_stride)
             : "auto (at most " + std::to_string(o.auto_max_train_frames) + " training frames)") +
        ", seed " + std::to_string(f.common.seed) + ".\n\n";
  md += "Frames: " + lab.counts.dump() + "\n\n";
  RunAndReportProtocols(
      protocols,
      [&](const std::string& p, const std::function<void(int, int)>& fold_progress) {
        return eval::RunSkeletonProtocol(table, lab, p, o, r_split, f.common.seed, f.common.threads,
                                         sc.classify.window_s, fold_progress);
      },
      lab.labels, title, f.common.out, &report, &timing, &md);

  // The final model, on every labelled frame.
  const auto t_train = std::chrono::steady_clock::now();
  const learn::LabelledFrames train =
      lab.frames.Strided(table, o.StrideFor(lab.frames.rows.size()));
  LogInfo(internal::Concat("training the final model on ", train.rows.size(), " frames"));
  const learn::SkeletonClassifier model = learn::SkeletonClassifier::Train(
      table, train, lab.labels, o, r_split, f.common.seed, f.common.threads);
  timing["final_model_s"] = SecondsSince(t_train);
  const std::string model_path = JoinPath(f.common.out, "model.json");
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
  WriteTrainingReport(f.common.out, report, md, &timing,
                      {{"skeleton_train", o.ToJson()},
                       {"skeleton_features", sc.features.ToJson()},
                       {"features", f.features},
                       {"mapping", f.mapping},
                       {"protocol", f.protocol},
                       {"seed", f.common.seed}},
                      model_path, start);
}

}  // namespace

void RegisterTrain(CLI::App& app) {
  CLI::App* train = AddCommand(&app, "train",
                               "Train classifiers (skeleton, hog).\n"
                               "Run 'hsm train skeleton --help' for the skeleton classifier,\n"
                               "'hsm train hog --help' for the HOG classifier on RGB-D data.");
  train->require_subcommand(1);
  static TrainSkeletonFlags flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      train, "skeleton",
      "Train and evaluate the skeleton context classifier (RBF SVM, thesis §4.1.2.4).\n"
      "Reads the feature table of 'hsm extract skeleton'. Classes come from a mapping of the\n"
      "data set's activities onto contexts (datasets/<set>/office-contexts.yaml) or, with\n"
      "--activities, are the activities themselves. Features are standardised; (C, gamma) is\n"
      "chosen by person-grouped inner cross-validation on the training persons only; sitting\n"
      "and standing get separate models (thesis) beside one joint model; probabilities are\n"
      "calibrated on person-held-out decision values (deterministic for a seed).\n\n"
      "Writes <out>/model.json (for 'hsm classify'), report.md / report.json (accuracy mean\n"
      "± std over folds, per-class recall, macro-F1, per person, per posture, confusion),\n"
      "confusion-<protocol>-<system>.png, timing.json and the effective config.\n\n"
      "Examples:\n"
      "  hsm train skeleton out/kard/features.csv --mapping datasets/kard/office-contexts.yaml\n"
      "      --protocol all --threads 2 --out out/kard-model\n"
      "  hsm train skeleton out/kard/features.csv --activities --out out/kard-activities");
  AddCommonFlags(c, &f->common, "out/train-skeleton");
  c->add_option("features", f->features, "features.csv of 'hsm extract skeleton'")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--mapping", f->mapping, "activity -> context mapping (hsm.label-mapping YAML)")
      ->check(CLI::ExistingFile);
  c->add_flag("--activities", f->activities, "classify the data set's own activity labels");
  c->add_option("--protocol", f->protocol,
                "lopo (leave one person out), lfo (leave 1/5 of the frames out, 10 repeats), "
                "all, or none (final model only)")
      ->capture_default_str();
  c->add_option("--feature-set", f->feature_set,
                "thesis (9 values), quantised (§2.4.1 bins), cartesian (hands as body-frame xyz) "
                "or windowed (cartesian + the hands' range and mean speed over the trailing "
                "skeleton_train.window_s); overrides the config");
  c->add_option("--models", f->models,
                "posture (sitting + standing models, and joint) or joint; overrides the config");
  c->add_option("--c", f->c, "fix C (with --gamma): no grid search")->check(CLI::PositiveNumber);
  c->add_option("--gamma", f->gamma, "fix gamma (with --c): no grid search")
      ->check(CLI::PositiveNumber);
  c->add_option("--frame-stride", f->frame_stride,
                "train on every n-th frame of each sequence (overrides the config)")
      ->check(CLI::PositiveNumber);
  c->add_flag("--no-calibration", f->no_calibration,
              "probabilities = the SVM's one-hot vote (no calibration folds)");
  c->add_option("--export-libsvm", f->export_libsvm,
                "also write the final joint model's standardised training data in libsvm "
                "format (to compare with svm-train)");
  c->add_option("--title", f->title, "data set name for the report and figures");
  c->callback([f] { RunTrainSkeleton(*f); });
  RegisterTrainHog(train);
}

}  // namespace hsm::app
