// hsm generate office: the embedded default data set (a drawn office, seeded routines, a
// patrolling robot's observation log).
#include "common.h"
#include "hsm/pipeline/generate.h"

namespace hsm::app {

void RegisterGenerate(CLI::App& app) {
  CLI::App* gen = app.add_subcommand("generate", "generate hsm's embedded default data");
  gen->require_subcommand(1);
  struct Flags {
    pipeline::GenerateOfficeOptions run;
    sim::OfficeRoutineOptions shown;  // the flags' values, defaults shown in --help
  };
  static Flags flags;  // outlives parsing: the callbacks run inside app.parse()
  auto* f = &flags;
  CLI::App* c = AddCommand(
      gen, "office",
      "A drawn office, people's routines and a robot's patrol log.\n\n"
      "A small drawn office (24 m x 14 m occupancy grid: four offices, corridor, meeting room,\n"
      "kitchen with sofa), people's seeded weekday/weekend routines of office contexts, and a\n"
      "robot patrolling with a camera whose posture classifier has accuracy --classifier.\n"
      "Writes to --out: office.yaml + office.pgm, places.yaml, observations.jsonl (hsm\n"
      "observation log with ground truth) and timelines/p<i>/ (ECAI-2016 timeline format).\n\n"
      "Example:\n"
      "  hsm generate office --people 4 --days 28 --seed 1 --out out/office-data");
  AddCommonFlags(c, &f->run.run, "out/office-data", kConfigFlag | kSeedFlag);
  // Flags override the config's `generate` section, which overrides the defaults.
  CLI::Option* people = c->add_option("--people", f->shown.people, "people, 1..8");
  CLI::Option* days = c->add_option("--days", f->shown.days, "days; day 0 is a Monday");
  CLI::Option* clf = c->add_option("--classifier", f->shown.classifier_diagonal,
                                   "posture classifier accuracy (confusion diagonal)");
  CLI::Option* absent =
      c->add_option("--absent", f->shown.absent_day_probability, "probability of a day away");
  for (CLI::Option* opt : {people, days, clf, absent}) opt->capture_default_str();
  RunInOutputFolder(c, &f->run.run, [f, people, days, clf, absent] {
    if (people->count()) f->run.people = f->shown.people;
    if (days->count()) f->run.days = f->shown.days;
    if (clf->count()) f->run.classifier_diagonal = f->shown.classifier_diagonal;
    if (absent->count()) f->run.absent_day_probability = f->shown.absent_day_probability;
    pipeline::RunGenerateOffice(f->run);
  });
}

}  // namespace hsm::app
