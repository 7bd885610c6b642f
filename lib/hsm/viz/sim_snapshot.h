#pragma once
// Snapshots of `hsm simulate` (thesis Fig. 4-17 / 4-18): the occupancy map, the PSLs coloured by
// the Instant map's most likely context (grey: no information; paler: more uncertain), the
// service points, the robot's path of the day and the robot, with a legend and the time.
#include <string>

#include "hsm/sim/simulator.h"

namespace hsm::viz {

// Writes the snapshot as PNG, atomically. IoError on failure.
void RenderSimSnapshot(const sim::SnapshotView& v, const std::string& png_path);

}  // namespace hsm::viz
