#pragma once
// The mode switch of thesis §4.3: mapping and passive servicing (MPS: traverse, map, serve on
// call) while the Instant map is uncertain, mapping and active servicing (MAS: plan with
// planner.h) once its entropy has dropped to the threshold or below.
#include <string>

namespace hsm::planning {

enum class Mode : int { kPassive = 0, kActive = 1 };

const char* ModeName(Mode m);  // "passive", "active"
// Passive when entropy (nats, as hsm::Entropy) > threshold, else active. ConfigError when the
// threshold is negative or not finite; DataError when the entropy is NaN.
Mode ChooseMode(double entropy, double threshold);

}  // namespace hsm::planning
