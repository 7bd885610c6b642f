#pragma once
// hsm map-replay: builds the Instant and Historical context maps from an observation log or an
// activity timeline.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct MapReplayOptions {
  RunOptions run;                 // the common flags the command takes
  std::vector<std::string> logs;  // --log: observation log(s), replayed in order
  std::string timeline;           // --timeline: activity timeline folder
  std::string map_yaml;           // --map: occupancy grid (ROS map_server YAML)
  std::string places_yaml;        // --places: named places YAML: places: [{name, pose: [x,y,th]}]
  std::string mapping;            // --mapping: timeline label mapping YAML (datasets/...)
  std::string resume;             // --resume: continue from maps written by map-replay
  double cell_size_m = 0.5;       // --cell-size: grid map cell size, metres
  // --classifier: timeline's simulated classifier: diagonal d, 'matrix' or a matrix file
  std::string classifier = "0.8";
  std::string classifier_mode = "sampled";  // --classifier-mode: row or sampled
  long long snapshot_every = 0;     // --snapshot-every: write maps every N records (0: never)
  std::string map_format = "json";  // --map-format: json (maps.json) or binary (maps.hsmb)
};

// Runs `hsm map-replay` (docs/commands/mapping.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunMapReplay(const MapReplayOptions& o);

}  // namespace hsm::pipeline
