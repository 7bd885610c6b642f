#include "hsm/planning/mode.h"

#include <cmath>

#include "hsm/core/error.h"

namespace hsm::planning {

const char* ModeName(Mode m) { return m == Mode::kPassive ? "passive" : "active"; }

Mode ChooseMode(double entropy, double threshold) {
  HSM_CHECK(std::isfinite(threshold) && threshold >= 0, ConfigError,
            "mode switch: the entropy threshold must be >= 0 nats, got ", threshold);
  HSM_CHECK(!std::isnan(entropy), DataError, "mode switch: the entropy is NaN");
  return entropy > threshold ? Mode::kPassive : Mode::kActive;
}

}  // namespace hsm::planning
