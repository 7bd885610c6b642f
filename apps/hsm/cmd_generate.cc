// hsm generate office: the embedded default data set (a drawn office, seeded routines, a
// patrolling robot's observation log).
#include "common.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/sim/routine_generator.h"

namespace hsm::app {

void RegisterGenerate(CLI::App& app) {
  CLI::App* gen = app.add_subcommand("generate", "generate hsm's embedded default data");
  gen->require_subcommand(1);
  struct Flags {
    CommonFlags common;
    sim::OfficeRoutineOptions o;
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
  AddCommonFlags(c, &f->common, "out/office-data", kConfigFlag | kSeedFlag);
  // Flags override the config's `generate` section, which overrides the defaults.
  CLI::Option* people = c->add_option("--people", f->o.people, "people, 1..8");
  CLI::Option* days = c->add_option("--days", f->o.days, "days; day 0 is a Monday");
  CLI::Option* clf = c->add_option("--classifier", f->o.classifier_diagonal,
                                   "posture classifier accuracy (confusion diagonal)");
  CLI::Option* absent =
      c->add_option("--absent", f->o.absent_day_probability, "probability of a day away");
  for (CLI::Option* opt : {people, days, clf, absent}) opt->capture_default_str();
  c->callback([f, people, days, clf, absent] {
    SetQuiet(f->common.quiet);
    sim::OfficeRoutineOptions o;
    Config cfg = LoadConfig(f->common);
    sim::ReadOfficeRoutineOptions(cfg.Child("generate"), &o);
    cfg.Finish();
    if (people->count()) o.people = f->o.people;
    if (days->count()) o.days = f->o.days;
    if (clf->count()) o.classifier_diagonal = f->o.classifier_diagonal;
    if (absent->count()) o.absent_day_probability = f->o.absent_day_probability;
    o.seed = f->common.seed;
    const long long n = sim::WriteOfficeDataset(o, f->common.out);
    WriteProvenance(f->common.out, {{"generate",
                                     {{"people", o.people},
                                      {"days", o.days},
                                      {"jitter_min", o.jitter_min},
                                      {"absent_day_probability", o.absent_day_probability},
                                      {"classifier_diagonal", o.classifier_diagonal},
                                      {"robot_fov_rad", o.robot_fov_rad},
                                      {"robot_range_m", o.robot_range_m},
                                      {"robot_dwell_min", o.robot_dwell_min}}},
                                    {"seed", o.seed}});
    LogInfo("generated " + std::to_string(o.people) + " people over " + std::to_string(o.days) +
            " days, " + std::to_string(n) + " observation records, in " + f->common.out);
  });
}

}  // namespace hsm::app
