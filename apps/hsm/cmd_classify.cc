// hsm classify: per-frame and window-smoothed context distributions from a skeleton model,
// written as observation-log evidence records that hsm map-replay reads directly.
#include "common.h"
#include "hsm/pipeline/classify.h"

namespace hsm::app {

void RegisterClassify(CLI::App& app) {
  static pipeline::ClassifyCommandOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      &app, "classify",
      "Context distributions of every frame from a skeleton model, as evidence records.\n"
      "Writes two observation logs (the schema hsm map-replay reads): <out>/frames.jsonl with\n"
      "P(context) of every valid frame, and <out>/evidence.jsonl with the mean over a trailing\n"
      "window (classify.window_s, default 1 s), one record per track every classify.every_s\n"
      "(default 1 s) -- the one to replay, since evidence at 30 Hz would count each second\n"
      "thirty times. All records observe --place; t = --start + the frame's time. With\n"
      "--mapping, records carry the mapped activity as 'truth' (map-replay then scores).\n"
      "Data sets' sequences all start at time 0: --back-to-back lays them end to end.\n\n"
      "Example:\n"
      "  hsm classify out/kard/features.csv --model out/kard-model/model.json --place Desk_A\n"
      "      --start 32400 --mapping datasets/kard/office-contexts.yaml --out out/kard-evidence\n"
      "  hsm map-replay --log out/kard-evidence/evidence.jsonl --places places.yaml ...");
  AddCommonFlags(c, &f->run, "out/classify", kConfigFlag);
  c->add_option("features", f->features, "features.csv of 'hsm extract skeleton'")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--model", f->model, "model.json of 'hsm train skeleton'")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--place", f->place, "place (named place or 'ix,iy' cell) the records observe")
      ->required();
  c->add_option("--start", f->start, "seconds added to every frame's time (default 0)");
  c->add_option("--mapping", f->mapping, "activity -> context mapping: adds 'truth'")
      ->check(CLI::ExistingFile);
  c->add_option("--window-s", f->window_s, "smoothing window in seconds (0: none)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--every-s", f->every_s, "seconds between smoothed records (0: every frame)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--source", f->source, "evidence source name (default skeleton)");
  c->add_option("--system", f->system, "posture (default) or joint");
  c->add_flag("--back-to-back", f->back_to_back,
              "lay the sequences one after another in time (each 1 s after the previous one "
              "ends) instead of at their recorded times; for data sets whose sequences all "
              "start at 0");
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunClassify(*f); });
}

}  // namespace hsm::app
