// hsm train skeleton: the RBF-SVM skeleton context classifier (thesis §4.1.2.4), evaluated
// leave-one-person-out and/or leave-frames-out, and a final model trained on every person.
#include "common.h"
#include "hsm/pipeline/train_skeleton.h"

namespace hsm::app {

void RegisterTrain(CLI::App& app) {
  CLI::App* train = AddCommand(&app, "train",
                               "Train classifiers (skeleton, hog).\n"
                               "Run 'hsm train skeleton --help' for the skeleton classifier,\n"
                               "'hsm train hog --help' for the HOG classifier on RGB-D data.");
  train->require_subcommand(1);
  static pipeline::TrainSkeletonOptions flags;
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
      "± std over folds, per-class recall, macro-F1, per person, per posture, confusion; a\n"
      "majority-class baseline beside the systems), confusion-<protocol>-<system>.png,\n"
      "timing.json and the effective config; with several tables, what shifts between them.\n\n"
      "Several feature tables (one per data set, each with its --mapping onto the same\n"
      "contexts) train on all their frames; --protocol lodo then leaves each data set out in\n"
      "turn: every parameter is chosen on the other sets, the figure is the held-out set's.\n\n"
      "Examples:\n"
      "  hsm train skeleton out/kard/features.csv --mapping datasets/kard/office-contexts.yaml\n"
      "      --protocol all --threads 2 --out out/kard-model\n"
      "  hsm train skeleton out/kard/features.csv --activities --out out/kard-activities\n"
      "  hsm train skeleton kard=out/kard/features.csv florence=out/florence/features.csv\n"
      "      --mapping datasets/kard/office-contexts.yaml\n"
      "      --mapping datasets/florence/office-contexts.yaml --protocol lodo --out out/lodo");
  AddCommonFlags(c, &f->run, "out/train-skeleton");
  c->add_option("features", f->features,
                "features.csv of 'hsm extract skeleton'; several ([NAME=]PATH, NAME default: the "
                "file's folder) are combined for --protocol lodo")
      ->required()
      ->check(NamedExistingFile());
  c->add_option("--mapping", f->mapping,
                "activity -> context mapping (hsm.label-mapping YAML); one, or one per feature "
                "table")
      ->check(CLI::ExistingFile);
  c->add_flag("--activities", f->activities, "classify the data set's own activity labels");
  c->add_option("--protocol", f->protocol,
                "lopo (leave one person out), lfo (leave 1/5 of the frames out, 10 repeats), "
                "lodo (leave one data set out: several feature tables), all, or none (final "
                "model only)")
      ->capture_default_str();
  c->add_option("--feature-set", f->feature_set,
                "thesis (9 values), quantised (§2.4.1 bins), cartesian (hands as body-frame xyz), "
                "windowed (cartesian + the hands' range and mean speed over the trailing "
                "skeleton_train.window_s) or body (windowed in the person's arm lengths); "
                "overrides the config");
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
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunTrainSkeleton(*f); });
  RegisterTrainHog(train);
  RegisterTrainObjects(train);
}

}  // namespace hsm::app
