#pragma once
// hsm map-merge: one map from several robots' map files of the same places and options.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct MapMergeOptions {
  RunOptions run;                   // the common flags the command takes
  std::vector<std::string> maps;    // map files of map-replay (JSON or binary); one: a copy
  std::string map_format = "json";  // --map-format: json (maps.json) or binary (maps.hsmb)
};

// Writes run.out/maps.json (or maps.hsmb). DataError when the files' mapping options or places
// differ.
void RunMapMerge(const MapMergeOptions& o);

}  // namespace hsm::pipeline
