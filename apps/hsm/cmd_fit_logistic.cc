// hsm fit-logistic: the eq. 2.5 evidence model P(E | C) of scalar evidence sources, fitted by
// maximum likelihood from labelled samples, with held-out calibration.
#include "common.h"
#include "hsm/pipeline/fit_logistic.h"

namespace hsm::app {

void RegisterFitLogistic(CLI::App& app) {
  static pipeline::FitLogisticCommandOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      &app, "fit-logistic",
      "Fit the eq. 2.5 evidence model P(context | C) of scalar evidence by maximum likelihood.\n"
      "For each evidence source C (a CSV value column, or the 'value' terms of observation logs\n"
      "whose record or person carries a 'truth'), fits w_e and b_e of thesis eq. 2.5 by\n"
      "L2-regularised multinomial logistic regression (Newton; reference class fixed). A sample\n"
      "label is a context or a --group of contexts (e.g. alone=...), whose probability is\n"
      "shared evenly among its contexts. Writes <out>/logistic.json (format hsm.logistic: give\n"
      "it to hsm map-replay as the mapping config's logistic_model), fit-report.md / .json with\n"
      "held-out log-likelihood, accuracy and expected calibration error, and per source\n"
      "reliability-<source>.png and curves-<source>.png. The held-out part is whole groups\n"
      "(--group-column, e.g. a sequence) when given, else a stratified random share; the written\n"
      "model is refitted on every sample.\n\n"
      "Examples:\n"
      "  hsm fit-logistic --csv out/groups/people.csv --source H.mprox --source H.ord \\\n"
      "      --group alone=concentrating,tired,relaxed,napping,neutral --out out/fit\n"
      "  (people.csv labels people 'social' or 'alone'; alone is every other context)\n"
      "  hsm fit-logistic --log evidence.jsonl --source H.mprox --allow-absent --out out/fit");
  AddCommonFlags(c, &f->run, "out/fit-logistic", kSeedFlag);
  c->add_option("--csv", f->csv, "labelled samples: CSV with a header")->check(CLI::ExistingFile);
  c->add_option("--log", f->logs, "labelled samples: observation log(s) (JSONL)")
      ->check(CLI::ExistingFile);
  c->add_option("--source", f->sources,
                "evidence source(s) to fit: CSV value columns (required with --csv); for logs a "
                "filter (default: every source with values)");
  c->add_option("--label-column", f->label_column, "CSV column of the sample labels")
      ->capture_default_str();
  c->add_option("--group-column", f->group_column,
                "CSV column naming each sample's group (e.g. sequence): held out whole");
  c->add_option("--labels", f->labels,
                "the model's contexts, comma separated (default: the six office contexts)");
  c->add_option("--group", f->group_specs,
                "NAME=CONTEXT,CONTEXT,...: a sample label meaning any of these contexts");
  c->add_flag("--allow-absent", f->options.allow_absent,
              "contexts without samples get probability ~e^-40 instead of an error");
  c->add_option("--test-fraction", f->options.test_fraction,
                "held-out share in [0, 1); 0: evaluate on the training samples")
      ->capture_default_str();
  c->add_option("--l2", f->options.fit.l2, "L2 penalty on the standardised slopes")
      ->capture_default_str();
  c->add_option("--bins", f->options.bins, "reliability-diagram bins")->capture_default_str();
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunFitLogistic(*f); });
}

}  // namespace hsm::app
