#pragma once
// hsm map-merge: one map from several robots' map files of the same places and options.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct MapMergeOptions {
  RunOptions run;                 // the common flags the command takes
  std::vector<std::string> maps;  // two or more maps.json of map-replay
};

// Writes run.out/maps.json. DataError when the files' mapping options or places differ.
void RunMapMerge(const MapMergeOptions& o);

}  // namespace hsm::pipeline
