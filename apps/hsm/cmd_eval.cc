// hsm eval timeline: the ECAI-2016 temporal-context benchmark protocol on hsm's maps.
#include "common.h"
#include "hsm/pipeline/eval_timeline.h"

namespace hsm::app {

void RegisterEval(CLI::App& app) {
  CLI::App* eval = app.add_subcommand("eval", "evaluation protocols and reports");
  eval->require_subcommand(1);
  static pipeline::EvalTimelineOptions
      flags;  // outlives parsing: the callbacks run inside app.parse()
  auto* f = &flags;
  CLI::App* t = AddCommand(
      eval, "timeline",
      "ECAI-2016 temporal-context benchmark on an activity timeline.\n\n"
      "For every minute whose true activity is not None, a simulated classifier (confusion\n"
      "matrix C: diagonal d, off-diagonal (1-d)/(K-1), or the dataset's confusion.matrix) gives\n"
      "the likelihood row C[true]; it is fused with the historical maps' priors and the\n"
      "temporal term (eq. 2.18); the posterior is sampled (--seed) to give the recognised\n"
      "label; the maps learn from that recognition only. Reports pooled accuracy and mean\n"
      "per-day accuracy for every variant x classifier as timeline-report.json and .md.\n\n"
      "Example:\n"
      "  hsm eval timeline $HSM_DATA/timelines/aruba --out out/ecai --threads 2");
  AddCommonFlags(t, &f->run, "out/eval-timeline");
  t->add_option("dir", f->dir, "timeline folder (activity.min, location.min, *.names)")
      ->required()
      ->check(CLI::ExistingDirectory);
  t->add_option("--classifiers", f->classifiers,
                "comma-separated: a diagonal d (0.2, 0.8, ...), 'matrix' (the dataset's "
                "confusion.matrix) or a matrix file")
      ->delimiter(',')
      ->capture_default_str();
  t->add_option("--variants", f->variants,
                "comma-separated subset of: none, T, day, day+T, day+week, day+week+T, "
                "'dirichlet day+week', 'dirichlet day+week+T', day+week+T-prior, 'dirichlet "
                "day+week+T-prior', auto (the mapping config as it is: hsm's model choice) and "
                "'candidate NAME' (one model-choice candidate alone) (default all)")
      ->delimiter(',');
  t->add_option("--mapping", f->mapping,
                "label mapping YAML onto other labels, e.g. datasets/aruba/office-contexts.yaml")
      ->check(CLI::ExistingFile);
  t->add_option("--learn-from", f->learn_from,
                "what the historical maps learn from: recognition (one-hot of the sampled "
                "label), recognition-likelihood (its confusion column C[.][j]) or posterior")
      ->capture_default_str();
  t->add_option("--classifier-mode", f->classifier_mode,
                "row: the benchmark's likelihood row C[true]; sampled: a detection j ~ C[true] "
                "and the likelihood column C[.][j]")
      ->capture_default_str();
  RunInOutputFolder(t, &f->run, [f] { RunEvalTimeline(*f); });
  RegisterEvalGroups(eval);
  RegisterEvalPosture(eval);
  RegisterEvalCompare(eval);
  RegisterEvalAnomalies(eval);
  RegisterEvalPresence(eval);
}

}  // namespace hsm::app
