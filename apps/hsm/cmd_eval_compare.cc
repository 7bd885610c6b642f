// hsm eval compare: two runs' headline figures side by side, and what regressed.
#include "common.h"
#include "hsm/core/log.h"
#include "hsm/pipeline/eval_compare.h"

namespace hsm::app {

void RegisterEvalCompare(CLI::App* eval) {
  static pipeline::EvalCompareOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      eval, "compare",
      "Compare the headline figures of two runs; exit 3 when one regressed.\n"
      "OLD and NEW are each a figures file (report/figures.json of the workflow), a workflow\n"
      "output folder, or a baselines YAML (figures: {name: {value, tolerance or\n"
      "relative_tolerance, better}}). Every figure of OLD is judged by OLD's rule (a baselines\n"
      "file's tolerance and direction; else the default: lower is better for a log-loss or a\n"
      "Brier score, higher otherwise; a figure in [0, 1] may move by 0.005, a speed-up by 25 %, "
      "any other by 1 %):\n"
      "regressed when NEW moved in the worse direction by more than that, improved when it moved\n"
      "the other way by more, missing when NEW lacks it. Prints a summary line and a table of\n"
      "what did not hold. Exit codes: 0 every figure holds or improved, 3 one regressed or is\n"
      "missing, 1 unreadable input, 2 usage.\n\n"
      "Examples:\n"
      "  hsm eval compare /data/nightly/2026-12-01 out/workflow\n"
      "  hsm eval compare bench/baselines.yaml out/workflow/report/figures.json --json\n"
      "  hsm eval compare bench/baselines.yaml out/workflow --bless bench/baselines.yaml");
  c->add_option("old", f->old_run, "the earlier run (or the baselines)")
      ->required()
      ->check(CLI::ExistingPath);
  c->add_option("new", f->new_run, "the run to judge")->required()->check(CLI::ExistingPath);
  c->add_flag("--json", f->json, "print JSON (format hsm.figure-comparison) instead of the table");
  c->add_flag("--all", f->all, "list the figures that hold too");
  c->add_option("--bless", f->bless,
                "write NEW's figures as a baselines YAML to this file, each with the rule it was "
                "judged by (OLD's tolerances kept)");
  static bool quiet = false;
  c->add_flag("--quiet", quiet, "no info messages (errors still print)");
  c->callback([f] {
    SetQuiet(quiet);
    ExitStatus() = pipeline::RunEvalCompare(*f);
  });
}

}  // namespace hsm::app
