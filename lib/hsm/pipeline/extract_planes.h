#pragma once
// hsm extract planes: the planes of organised point clouds (PCD files) and the large structures
// they are (thesis §2.3.2: floor, walls, table and desk surfaces; perception/planes.h), with a
// picture per cloud, and the table plane scored against a labelled cloud's table points.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct ExtractPlanesOptions {
  RunOptions run;                   // the common flags the command takes
  std::vector<std::string> inputs;  // <inputs>: PCD files, or folders searched for *.pcd
  double focal_px = 525.0;          // --focal-px: the camera's focal length, pixels (areas)
  // --table-labels LO-HI: the labels of a labelled cloud's supporting table (mOSD: 1-9); the
  // table plane is then scored by point IoU against them ("" = no scoring)
  std::string table_labels;
};

// Runs `hsm extract planes` (docs/commands/objects.md): reads, computes and writes into
// o.run.out; hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunExtractPlanes(const ExtractPlanesOptions& o);

}  // namespace hsm::pipeline
