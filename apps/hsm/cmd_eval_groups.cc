// hsm eval groups: conversational-group detection on the F-formation data sets, its parameters
// chosen by leave-one-set-out cross-validation.
#include "common.h"
#include "hsm/pipeline/eval_groups.h"

namespace hsm::app {

void RegisterEvalGroups(CLI::App* eval) {
  static pipeline::EvalGroupsOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      eval, "groups",
      "Conversational-group detection on F-formation data sets, cross-validated across sets.\n"
      "The data sets are the first folders below DIR (coffeebreak, gdet, synth in\n"
      "$HSM_DATA/groups). Leave-one-set-out: for each set, the detector and its parameters are\n"
      "chosen on the other sets and scored on it with the F-formation metric (a detected group\n"
      "matches a ground-truth one when |G n GT| / max(|G|, |GT|) >= T, T = 2/3 and T = 1;\n"
      "precision, recall, F1 over the annotated frames). Methods, each on its own grid: the\n"
      "thesis' proximity index thresholded (eq. 2.3) with connected components, GCFF's o-space\n"
      "energy (Setti et al. 2015), hsm's o-space voting with a crowding prior and a facing limit\n"
      "(the default detector), and the best over all grids. Writes groups-eval.md and\n"
      "groups-eval.json (deterministic, whatever --threads).\n\n"
      "Example:\n"
      "  hsm eval groups $HSM_DATA/groups --out out/groups-eval --threads 2");
  AddCommonFlags(c, &f->run, "out/eval-groups", kThreadsFlag | kSeedFlag);
  c->add_option("dir", f->dir, "root folder of the group data sets")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->add_option("--unit-m", f->unit_m, "metres per position unit of the data sets")
      ->capture_default_str();
  c->add_option("--resample", f->resample,
                "frames per recorded frame: insert interpolated frames (positions linear, "
                "headings along the shorter arc), as a faster tracker sees the scene; the noise "
                "then applies to every frame")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  c->add_option("--heading-noise-deg", f->heading_noise_deg,
                "perturb every heading by von Mises noise of about this many degrees (--seed), "
                "as a body-orientation tracker would; 0 = the data as it is")
      ->capture_default_str();
  c->add_option("--noisy-copies-deg", f->noisy_copies_deg,
                "also score a copy of every set whose headings carry von Mises noise of about "
                "this many degrees (--seed + 1); a copy leaves the training sets with its "
                "original, and the final choice is made on both: 0 = none")
      ->capture_default_str();
  c->add_option("--heading-smoothing", f->heading_smoothing,
                "comma-separated heading smoothing windows (frames) searched in the o-space grid "
                "(1 = none)")
      ->delimiter(',')
      ->capture_default_str();
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunEvalGroups(*f); });
}

}  // namespace hsm::app
