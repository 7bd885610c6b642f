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
  AddCommonFlags(c, &f->common, "out/office-data");
  c->add_option("--people", f->o.people, "people, 1..8")->capture_default_str();
  c->add_option("--days", f->o.days, "days; day 0 is a Monday")->capture_default_str();
  c->add_option("--classifier", f->o.classifier_diagonal,
                "posture classifier accuracy (confusion diagonal)")
      ->capture_default_str();
  c->add_option("--absent", f->o.absent_day_probability, "probability of a day away")
      ->capture_default_str();
  c->callback([f] {
    SetQuiet(f->common.quiet);
    f->o.seed = f->common.seed;
    const long long n = sim::WriteOfficeDataset(f->o, f->common.out);
    WriteProvenance(f->common.out, {{"people", f->o.people},
                                    {"days", f->o.days},
                                    {"classifier_diagonal", f->o.classifier_diagonal},
                                    {"absent_day_probability", f->o.absent_day_probability},
                                    {"seed", f->o.seed}});
    LogInfo("generated " + std::to_string(f->o.people) + " people over " +
            std::to_string(f->o.days) + " days, " + std::to_string(n) +
            " observation records, in " + f->common.out);
  });
}

}  // namespace hsm::app
