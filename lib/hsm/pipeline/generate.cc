#include "hsm/pipeline/generate.h"

#include "hsm/core/file.h"
#include "hsm/core/log.h"

namespace hsm::pipeline {

void RunGenerateOffice(const GenerateOfficeOptions& f) {
  SetQuiet(f.run.quiet);
  sim::OfficeRoutineOptions o;
  Config cfg = LoadConfig(f.run);
  sim::ReadOfficeRoutineOptions(cfg.Child("generate"), &o);
  cfg.Finish();
  if (f.people) o.people = *f.people;
  if (f.days) o.days = *f.days;
  if (f.classifier_diagonal) o.classifier_diagonal = *f.classifier_diagonal;
  if (f.absent_day_probability) o.absent_day_probability = *f.absent_day_probability;
  o.seed = f.run.seed;
  const long long n = sim::WriteOfficeDataset(o, f.run.out);
  Json rhythms = Json::array();
  for (const auto& r : o.rhythms)
    rhythms.push_back({{"period_h", r.period_h},
                       {"duty", r.duty},
                       {"phase_h", r.phase_h},
                       {"place", r.place},
                       {"context", r.context},
                       {"otherwise", r.otherwise}});
  WriteProvenance(f.run.out, {{"generate",
                               {{"people", o.people},
                                {"days", o.days},
                                {"jitter_min", o.jitter_min},
                                {"absent_day_probability", o.absent_day_probability},
                                {"classifier_diagonal", o.classifier_diagonal},
                                {"robot_fov_rad", o.robot_fov_rad},
                                {"robot_range_m", o.robot_range_m},
                                {"robot_dwell_min", o.robot_dwell_min},
                                {"rhythms", rhythms}}},
                              {"seed", o.seed}});
  LogInfo("generated " + std::to_string(o.people) + " people over " + std::to_string(o.days) +
          " days, " + std::to_string(n) + " observation records, in " + f.run.out);
}

}  // namespace hsm::pipeline
