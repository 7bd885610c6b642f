// hsm eval posture: the sitting / standing rules scored on skeleton data sets.
#include "common.h"
#include "hsm/pipeline/eval_posture.h"

namespace hsm::app {

void RegisterEvalPosture(CLI::App* eval) {
  static pipeline::EvalPostureOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      eval, "posture",
      "Sitting vs standing accuracy of the posture rules on skeleton feature tables.\n"
      "The truth comes from each set's activities: a label mapping (--truth) of every activity\n"
      "onto standing, sitting, sitting_down, standing_up or null (no truth); of a sitting_down /\n"
      "standing_up clip only the first and last --edge-fraction are scored. Both rules of the\n"
      "skeleton_features section are scored at the configured thresholds: head_height (the\n"
      "thesis: the head's height above the lower foot) and legs (the thighs' angle to down).\n"
      "With several tables, each rule's threshold is also chosen leaving one data set out.\n"
      "Writes posture-report.md and posture-report.json.\n\n"
      "Example:\n"
      "  hsm eval posture kard=out/kard/features.csv florence=out/florence/features.csv \\\n"
      "      --truth datasets/kard/posture.yaml --truth datasets/florence/posture.yaml \\\n"
      "      --out out/posture");
  AddCommonFlags(c, &f->run, "out/eval-posture", kConfigFlag);
  c->add_option("features", f->tables,
                "feature tables of `hsm extract skeleton`, NAME=PATH or PATH (named after its "
                "folder)")
      ->required()
      ->check(NamedExistingFile());
  c->add_option("--truth", f->truth,
                "posture truth mapping (hsm.label-mapping onto standing, sitting, sitting_down, "
                "standing_up): one per table, or one for all")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--edge-fraction", f->edge_fraction,
                "fraction of a sit-down / stand-up clip scored at each end")
      ->capture_default_str();
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunEvalPosture(*f); });
}

}  // namespace hsm::app
