// hsm eval presence: where the person will be, a week ahead, against per-slot frequencies and
// FreMEn.
#include "common.h"
#include "hsm/pipeline/eval_presence.h"

namespace hsm::app {

void RegisterEvalPresence(CLI::App* eval) {
  static pipeline::EvalPresenceOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      eval, "presence",
      "P(the person is at a place | t), predicted a week ahead, on an activity timeline's\n"
      "locations. For every test week (from --first-test-week on) each model learns from every\n"
      "minute before it and predicts the whole week; each (minute, place) is one outcome.\n"
      "Models: hsm (a presence map: one cell whose labels are the places, the --config\n"
      "mapping: section's periodic maps and model choice), frequency (per hour of the week, the\n"
      "share of past minutes at the place, half a count of prior) and fremen (FreMEn of\n"
      "--fremen-order per place: the mean plus the strongest spectral components among the\n"
      "periods one week / i, i = 1 .. 168). Writes presence.json and presence.md (Brier score,\n"
      "log-loss, ECE per model) and reliability-presence-<model>.png.\n\n"
      "Example:\n"
      "  hsm eval presence $HSM_DATA/timelines/aruba --threads 2 --out out/presence");
  AddCommonFlags(c, &f->run, "out/eval-presence");
  c->add_option("dir", f->dir, "timeline folder (activity.min, location.min, *.names)")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->add_option("--first-test-week", f->first_test_week,
                "the first week predicted (the weeks before it are the first history)")
      ->capture_default_str();
  c->add_option("--fremen-order", f->fremen_order, "FreMEn's number of periodic components")
      ->capture_default_str();
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunEvalPresence(*f); });
}

}  // namespace hsm::app
