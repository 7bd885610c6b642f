// hsm eval anomalies: routine anomalies planted into a timeline, found by the maps' surprisal.
#include "common.h"
#include "hsm/pipeline/eval_anomalies.h"

namespace hsm::app {

void RegisterEvalAnomalies(CLI::App* eval) {
  static pipeline::EvalAnomaliesOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      eval, "anomalies",
      "How well the maps tell an unusual hour or day from a usual one, on an activity timeline.\n"
      "Two sets of maps learn from what they observe, minute by minute, after scoring it: the\n"
      "context of each place (--config mapping:) and a presence map of where the person is. A\n"
      "minute's surprisal is -ln P(place | t) - ln P(activity | place, t) under the maps'\n"
      "periodic priors (the routine, not the last minutes); a unit's score is its mean.\n\n"
      "Anomalies are planted, each kind in a replay of its own, into a random half (--seed) of\n"
      "the last --test-days days, one a day:\n"
      "  context  a window's activities replaced by another activity      (units: windows)\n"
      "  absent   a window spent at the place named Outside, unlabelled   (units: windows)\n"
      "  swap     the day replaced by a training day of another weekday   (units: days)\n"
      "An anomaly goes only where it changes something (a window at least a quarter labelled,\n"
      "or away from Outside; a day differing in a tenth of its minutes).\n"
      "Reports per kind the ROC AUC over the test units, and a threshold chosen on the days\n"
      "before them (as many, nothing planted: flagging --false-alarm-rate of their units) with\n"
      "its TPR and FPR on the test units. Writes\n"
      "anomalies.json, anomalies.md, anomalies.csv (every unit's score) and roc.png.\n\n"
      "Example:\n"
      "  hsm eval anomalies $HSM_DATA/timelines/aruba --threads 2 --out out/anomalies");
  AddCommonFlags(c, &f->run, "out/eval-anomalies");
  c->add_option("dir", f->dir, "timeline folder (activity.min, location.min, *.names)")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->add_option("--mapping", f->mapping,
                "label mapping YAML of the activities, e.g. datasets/aruba/office-contexts.yaml")
      ->check(CLI::ExistingFile);
  c->add_option("--test-days", f->test_days,
                "the last days, where anomalies are planted and scored (at least a week must "
                "come before them)")
      ->capture_default_str();
  c->add_option("--window-h", f->window_h, "hours a window unit spans (dividing 24)")
      ->capture_default_str();
  c->add_option("--false-alarm-rate", f->false_alarm_rate,
                "share of the calibration days' units the threshold flags, in (0, 1)")
      ->capture_default_str();
  c->add_option("--kinds", f->kinds, "comma-separated subset of context, absent, swap")
      ->delimiter(',')
      ->capture_default_str();
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunEvalAnomalies(*f); });
}

}  // namespace hsm::app
