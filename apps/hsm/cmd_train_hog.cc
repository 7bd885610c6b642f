// hsm train hog: the HOG context classifier of thesis §4.1.2.3 (linear SVM over view-segment x
// context subclasses) on rendered RGB-D data, evaluated leave-one-person-out and leave-frames-out
// beside the skeleton classifier on the same frames, and a final model for hsm extract rgbd.
#include "common.h"
#include "hsm/pipeline/train_hog.h"

namespace hsm::app {

void RegisterTrainHog(CLI::App* train) {
  static pipeline::TrainHogOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      train, "hog",
      "Train and evaluate the HOG context classifier (thesis §4.1.2.3) on rendered RGB-D data.\n"
      "Reads the output of 'hsm render' (render.json and its view folders). In every frame of a\n"
      "sequence the mapping sends to a context, the depth detector (§4.1.2.2) finds the person;\n"
      "HOG (OpenCV) is computed on the depth and intensity crops; the view-angle segment (8 of\n"
      "45 degrees around the person) x context is the subclass (48 for six contexts) of a\n"
      "linear SVM (liblinear) whose prediction maps back to the context. Evaluated leave one\n"
      "person out and leave 1/5 of the frames out (10 repeats), beside a flat linear SVM,\n"
      "the skeleton classifier on the renderer's skeletons of the same frames and the\n"
      "majority-class baseline (the training folds' most frequent context), same folds.\n"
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
      "      --out out/hog-kard\n"
      "  hsm train hog kard=out/render-kard florence=out/render-florence --mapping\n"
      "      datasets/kard/office-contexts.yaml --mapping datasets/florence/office-contexts.yaml\n"
      "      --protocol lodo --threads 2 --out out/hog-lodo");
  AddCommonFlags(c, &f->run, "out/train-hog");
  c->add_option("render", f->renders,
                "output folder(s) of hsm render; several ([NAME=]DIR, NAME default: the folder's "
                "name) are combined for --protocol lodo")
      ->required();
  c->add_option("--mapping", f->mappings,
                "activity -> context mapping (hsm.label-mapping YAML): one for every render "
                "folder, or one for all")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--protocol", f->protocol,
                "lopo, lfo, lodo (leave one data set out: several render folders), all or none "
                "(final model only)")
      ->capture_default_str();
  c->add_option("--channels", f->channels, "HOG on depth, intensity or both (overrides hog:)");
  c->add_option("--c", f->c, "the linear SVM's C (overrides hog.c)")->check(CLI::PositiveNumber);
  c->add_option("--frame-stride", f->frame_stride, "use every n-th frame of each view")
      ->check(CLI::PositiveNumber);
  c->add_flag("--skip-bad", f->skip_bad, "skip and count bad frames instead of stopping");
  c->add_flag("--no-skeleton", f->no_skeleton, "leave the skeleton classifier out");
  c->add_option("--title", f->title, "data set name for the report and figures");
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunTrainHog(*f); });
}

}  // namespace hsm::app
