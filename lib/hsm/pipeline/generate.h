#pragma once
// hsm generate office: the embedded default data set (a drawn office, seeded routines, a
// patrolling robot's observation log).
#include <optional>

#include "hsm/pipeline/common.h"
#include "hsm/sim/routine_generator.h"

namespace hsm::pipeline {

struct GenerateOfficeOptions {
  RunOptions run;  // the common flags the command takes
  // Given values override the config's `generate:` section, which overrides the defaults of
  // sim::OfficeRoutineOptions.
  std::optional<int> people;                     // 1..8
  std::optional<int> days;                       // day 0 is a Monday
  std::optional<double> classifier_diagonal;     // posture classifier accuracy
  std::optional<double> absent_day_probability;  // probability of a day away
};

// Writes the data set into run.out (sim::WriteOfficeDataset) and its provenance.
void RunGenerateOffice(const GenerateOfficeOptions& o);

}  // namespace hsm::pipeline
