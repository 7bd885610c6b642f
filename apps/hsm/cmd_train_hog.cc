// hsm train hog: the HOG context classifier of thesis §4.1.2.3 (linear SVM over view-segment x
// context subclasses) on rendered RGB-D data, evaluated leave-one-person-out and leave-frames-out
// beside the skeleton classifier on the same frames, and a final model for hsm extract rgbd.
#include <chrono>
#include <cstdio>
#include <optional>

#include "common.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/eval/hog_eval.h"
#include "hsm/eval/render.h"
#include "hsm/eval/skeleton_config.h"

namespace hsm::app {
namespace {

struct TrainHogFlags {
  CommonFlags common;
  std::string render;
  std::string mapping;
  std::string protocol = "all";
  std::string channels;
  double c = 0;
  int frame_stride = 0;
  bool skip_bad = false;
  bool no_skeleton = false;
  std::string title;
};

void RunTrainHog(const TrainHogFlags& f) {
  SetQuiet(f.common.quiet);
  const auto start = std::chrono::steady_clock::now();
  Config cfg = LoadConfig(f.common);
  eval::HogDataOptions data;
  perception::ReadHumanDetectionOptions(cfg.Child("detection"), &data.detection);
  const Config hc = cfg.Child("hog");
  perception::ReadHogOptions(hc, &data.hog);
  hc.Get("segments", &data.segments);
  hc.Get("frame_stride", &data.frame_stride);
  hc.Get("min_iou", &data.min_iou);
  eval::HogProtocolOptions po;
  hc.Get("c", &po.svm.c);
  hc.Get("eps", &po.svm.eps);
  hc.Get("bias", &po.svm.bias);
  hc.Get("solver", &po.svm.solver);
  hc.Get("calibration_folds", &po.calibration_folds);
  const eval::SkeletonConfig sc = eval::ReadSkeletonConfig(cfg);
  cfg.Finish();
  data.skeleton = sc.features;
  if (!f.channels.empty()) data.hog.channels = f.channels;
  if (f.c > 0) po.svm.c = f.c;
  if (f.frame_stride > 0) data.frame_stride = f.frame_stride;
  data.skip_bad = f.skip_bad;
  data.threads = f.common.threads;
  try {
    data.Check();
    po.svm.Check();
    HSM_CHECK(po.calibration_folds == 0 || po.calibration_folds >= 2, ConfigError,
              "hog.calibration_folds must be 0 or >= 2, got ", po.calibration_folds);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  po.skeleton = sc.train;
  po.r_split_mm = sc.features.r_split_mm;
  po.with_skeleton = !f.no_skeleton;
  po.seed = f.common.seed;
  po.threads = f.common.threads;
  po.smooth_window_s = sc.classify.window_s;
  std::vector<std::string> protocols;
  if (f.protocol == "all") {
    protocols = {"lopo", "lfo"};
  } else if (f.protocol != "none") {
    HSM_CHECK(f.protocol == "lopo" || f.protocol == "lfo", UsageError,
              "--protocol must be lopo, lfo, all or none (got '", f.protocol, "')");
    protocols = {f.protocol};
  }

  const auto t_read = std::chrono::steady_clock::now();
  std::optional<Progress> load_bar;
  const eval::HogData d = eval::LoadHogData(f.render, f.mapping, data, [&](int done, int total) {
    if (!load_bar) load_bar.emplace("hog features", f.common.quiet ? 0 : total);
    load_bar->Update(done);
  });
  if (load_bar) load_bar->Finish();
  const double read_s = SecondsSince(t_read);
  LogInfo(internal::Concat(
      d.samples.size(), " frames with features from ", d.views.size(), " views (",
      d.counts["missed_detections"].get<long>(), " frames without a matching detection, ",
      d.counts["invalid_skeletons"].get<long>(), " invalid skeletons), ",
      perception::HogExtractor(d.hog).dim(), " HOG values each, in ", read_s, " s"));
  int classes = 0;
  for (const auto& [name, n] : d.counts["per_class"].items()) classes += n.get<long>() > 0;
  HSM_CHECK(classes >= 2, DataError, f.render, ": the frames show ", classes,
            " context(s); a classifier needs at least 2 (render more sequences, e.g. "
            "hsm render --max-sequences 0 --mapping ...)");
  for (const Json& why : d.counts["bad_frame_reasons"])
    LogWarning("skipped: " + why.get<std::string>());
  MakeDirs(f.common.out);
  // The skeleton side's features, as hsm extract skeleton writes them (hsm train skeleton reads
  // it).
  perception::WriteFeatureTable(JoinPath(f.common.out, "skeleton-features.csv"), d.skeleton);
  const std::string title = f.title.empty() ? f.render : f.title;
  Json report = JsonHeader("hog-report", 1);
  report["render"] = f.render;
  report["mapping"] = f.mapping;
  report["labels"] = d.labels.names();
  report["counts"] = d.counts;
  report["hog"] = d.hog.ToJson();
  report["segments"] = d.segments;
  report["svm"] = po.svm.ToJson();
  report["seed"] = f.common.seed;
  Json timing = {{"features_s", read_s},
                 {"features_ms_per_frame",
                  1000 * read_s / std::max<double>(1, d.counts["frames"].get<double>())}};
  std::string md = "# HOG context classifier: " + title + "\n\n";
  md += "Rendered data `" + f.render + "`, contexts from `" + f.mapping + "`; HOG on " +
        d.hog.channels + " (window " + std::to_string(d.hog.window_w) + " x " +
        std::to_string(d.hog.window_h) + ", cells " + std::to_string(d.hog.cell_px) + " px, " +
        std::to_string(d.hog.bins) +
        " bins: " + std::to_string(perception::HogExtractor(d.hog).dim()) + " values), " +
        std::to_string(d.segments) + " view segments x " + std::to_string(d.labels.size()) +
        " contexts as subclasses, linear SVM C " + internal::Concat(po.svm.c) + ", seed " +
        std::to_string(f.common.seed) + ".\n\n";
  md +=
      "Systems: `hog` (the thesis: one linear SVM class per view segment and context, mapped "
      "back to the context), `hog-flat` (one class per context, no view subclasses)" +
      std::string(po.with_skeleton ? ", and the skeleton classifier (`posture`, `joint`, as "
                                     "`hsm train skeleton`) on the renderer's ground-truth "
                                     "skeletons of the same frames, on the same folds"
                                   : "") +
      ".\n\nFrames: " + d.counts.dump() + "\n\n";
  RunAndReportProtocols(
      protocols,
      [&](const std::string& p, const std::function<void(int, int)>& fold_progress) {
        return eval::RunHogProtocol(d, p, po, fold_progress);
      },
      d.labels, title, f.common.out, &report, &timing, &md);

  const auto t_train = std::chrono::steady_clock::now();
  const eval::HogModel model =
      eval::HogModel::Train(d, {}, true, po.svm, po.calibration_folds, f.common.seed);
  timing["final_model_s"] = SecondsSince(t_train);
  const std::string model_path = JoinPath(f.common.out, "model.json");
  WriteJsonFile(model_path, model.ToJson(), false);
  md += "## Final model\n\n`model.json`: trained on all " + std::to_string(d.samples.size()) +
        " frames, " + std::to_string(model.svm.subclasses().size()) +
        " subclasses present, softmax temperature " + internal::Concat(model.svm.temperature()) +
        ". Use it with `hsm extract rgbd --model`.\n";
  WriteTrainingReport(f.common.out, report, md, &timing,
                      {{"render", f.render},
                       {"mapping", f.mapping},
                       {"hog", d.hog.ToJson()},
                       {"segments", d.segments},
                       {"frame_stride", data.frame_stride},
                       {"min_iou", data.min_iou},
                       {"svm", po.svm.ToJson()},
                       {"protocol", f.protocol},
                       {"seed", f.common.seed}},
                      model_path, start);
}

}  // namespace

void RegisterTrainHog(CLI::App* train) {
  static TrainHogFlags flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      train, "hog",
      "Train and evaluate the HOG context classifier (thesis §4.1.2.3) on rendered RGB-D data.\n"
      "Reads the output of 'hsm render' (render.json and its view folders). In every frame of a\n"
      "sequence the mapping sends to a context, the depth detector (§4.1.2.2) finds the person;\n"
      "HOG (OpenCV) is computed on the depth and intensity crops; the view-angle segment (8 of\n"
      "45 degrees around the person) x context is the subclass (48 for six contexts) of a\n"
      "linear SVM (liblinear) whose prediction maps back to the context. Evaluated leave one\n"
      "person out and leave 1/5 of the frames out (10 repeats), beside a flat linear SVM and\n"
      "the skeleton classifier on the renderer's skeletons of the same frames, same folds.\n"
      "--config may hold hog: (window_w, window_h, cell_px, bins, channels, depth_range_m,\n"
      "segments, frame_stride, min_iou, c, eps, bias, solver, calibration_folds), detection: (as "
      "hsm "
      "extract rgbd) and the\n"
      "skeleton sections of hsm train skeleton.\n\n"
      "Writes <out>/model.json (for 'hsm extract rgbd --model'), report.md / report.json,\n"
      "confusion-<protocol>-<system>.png, skeleton-features.csv (the skeleton side's features\n"
      "of the same frames), timing.json and the effective config.\n\n"
      "Example:\n"
      "  hsm render --skeletons $HSM_DATA/skeletons/kard --format kard --views 8 --stride 10\n"
      "      --mapping datasets/kard/office-contexts.yaml --out out/render-kard\n"
      "  hsm train hog out/render-kard --mapping datasets/kard/office-contexts.yaml --threads 2\n"
      "      --out out/hog-kard");
  AddCommonFlags(c, &f->common, "out/train-hog");
  c->add_option("render", f->render, "output folder of hsm render")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->add_option("--mapping", f->mapping, "activity -> context mapping (hsm.label-mapping YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--protocol", f->protocol, "lopo, lfo, all or none (final model only)")
      ->capture_default_str();
  c->add_option("--channels", f->channels, "HOG on depth, intensity or both (overrides hog:)");
  c->add_option("--c", f->c, "the linear SVM's C (overrides hog.c)")->check(CLI::PositiveNumber);
  c->add_option("--frame-stride", f->frame_stride, "use every n-th frame of each view")
      ->check(CLI::PositiveNumber);
  c->add_flag("--skip-bad", f->skip_bad, "skip and count bad frames instead of stopping");
  c->add_flag("--no-skeleton", f->no_skeleton, "leave the skeleton classifier out");
  c->add_option("--title", f->title, "data set name for the report and figures");
  c->callback([f] { RunTrainHog(*f); });
}

}  // namespace hsm::app
