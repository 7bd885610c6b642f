#pragma once
// Seeded random planning problems for tests and benchmarks: an office of `people` PSLs (p0, p1,
// ...) and a kitchen placed uniformly in a 30 m x 20 m floor, straight-line travel at 0.5 m/s,
// a 30-step forecast (60 s steps) per PSL whose dominant context (probability 0.55-0.9, the rest
// spread at random) changes every 3-12 steps, presence 0.6-1, and `candidates` task instances of
// random types of `table` on random PSLs (deliveries: a pickup PSL and a random priority).
#include <cstdint>

#include "hsm/planning/behaviour_table.h"
#include "hsm/planning/planner.h"

namespace hsm::planning {

// The same (candidates, people, seed, table) always gives the same problem.
PlanningProblem RandomProblem(int candidates, uint64_t seed, const BehaviourTable& table,
                              int people = 5);

}  // namespace hsm::planning
