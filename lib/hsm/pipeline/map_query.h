#pragma once
// hsm map-query: the context distribution of a place at a time, from a map file.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct MapQueryOptions {
  std::string maps;  // <maps>: maps.json
  // --place: place name(s) or grid cells 'ix,iy' (default: all known)
  std::vector<std::string> places;
  // --time: seconds, 'day D HH:MM' or 'HH:MM' (default: the map's last observation)
  std::string time;
  int steps = 0;         // --steps: also predict N transition steps ahead
  bool json = false;     // --json: print JSON (format hsm.query) instead of text
  std::string png;       // --png: also draw the grid map at --time to this PNG
  std::string map_yaml;  // --map: occupancy map for --png (default: the one in the file)
};

// Runs `hsm map-query` (docs/commands/mapping.md): prints the query (text, or JSON with --json)
// to stdout and draws --png; hsm::Error subclasses on bad input.
void RunMapQuery(const MapQueryOptions& o);

}  // namespace hsm::pipeline
