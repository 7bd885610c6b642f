#pragma once
// Map files (format hsm.maps): the mapping options, the places, the Instant map and every
// Historical map, in versioned JSON (maps.json) or the same document as a binary file
// (maps.hsmb: core/binary_json.h, each historical cell's slots packed as float32 bytes).
// `hsm map-replay --resume` continues from either and `hsm map-query`, `map-merge` and `plan`
// read both.
#include <memory>
#include <string>

#include "hsm/core/json.h"
#include "hsm/grid/places.h"
#include "hsm/mapping/context_mapper.h"
#include "hsm/mapping/replay.h"

namespace hsm::mapping {

constexpr int kMapFileVersion = 1;

Json PlacesToJson(const grid::PlaceSet& places);
grid::PlaceSet PlacesFromJson(const Json& j, const std::string& where);

// The whole state. `occupancy_yaml` (may be empty) is recorded so renders can find the map.
// packed: historical cells as float32 byte strings (for binary files; JSON has no bytes).
Json MapsToJson(const ContextMapper& mapper, const grid::PlaceSet& places, const ReplayStats& stats,
                const std::string& occupancy_yaml, bool packed = false);

// Whether a map path names the binary format (it ends in .hsmb).
bool IsBinaryMapPath(const std::string& path);
// Writes the maps atomically: binary when IsBinaryMapPath(path), else JSON.
void WriteMapFile(const std::string& path, const ContextMapper& mapper,
                  const grid::PlaceSet& places, const ReplayStats& stats,
                  const std::string& occupancy_yaml);

struct LoadedMaps {
  MappingOptions options;
  grid::PlaceSet places;
  std::unique_ptr<ContextMapper> mapper;
  ReplayStats stats;  // of the run(s) that wrote the file
  std::string occupancy_yaml;
};
// Merges `from` into `into` (same options): historical maps per HistoricalMap::Merge, the
// Instant map keeps each cell's most recently fused estimate.
void MergeMaps(const ContextMapper& from, ContextMapper* into);

// Reads and checks a map file, JSON or binary by its first bytes (DataError naming the file on
// any inconsistency: a binary file cut short, a wrong checksum, a version from a newer hsm).
LoadedMaps ReadMapFile(const std::string& path);

}  // namespace hsm::mapping
