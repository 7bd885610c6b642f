#include "hsm/pipeline/map_merge.h"

#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/mapping/map_file.h"

namespace hsm::pipeline {

void RunMapMerge(const MapMergeOptions& f) {
  SetQuiet(f.run.quiet);
  HSM_CHECK(!f.maps.empty(), UsageError, "give one map file or more");
  MapFileExtension(f.map_format);  // checked before any work
  mapping::LoadedMaps base = mapping::ReadMapFile(f.maps[0]);
  const Json base_places = mapping::PlacesToJson(base.places);
  for (size_t i = 1; i < f.maps.size(); ++i) {
    mapping::LoadedMaps other = mapping::ReadMapFile(f.maps[i]);
    HSM_CHECK(other.options.ToJson() == base.options.ToJson(), DataError, f.maps[i],
              ": its mapping options differ from ", f.maps[0], "'s");
    HSM_CHECK(mapping::PlacesToJson(other.places) == base_places, DataError, f.maps[i],
              ": its places differ from ", f.maps[0], "'s");
    mapping::MergeMaps(*other.mapper, base.mapper.get());
    base.stats.Add(other.stats);
  }
  MakeDirs(f.run.out);
  const std::string path = JoinPath(f.run.out, "maps" + MapFileExtension(f.map_format));
  mapping::WriteMapFile(path, *base.mapper, base.places, base.stats, base.occupancy_yaml);
  WriteProvenance(f.run.out, {{"mapping", base.options.ToJson()}, {"merged", f.maps}});
  LogInfo(f.maps.size() == 1 ? "copied " + f.maps[0] + " to " + path
                             : "merged " + std::to_string(f.maps.size()) + " maps into " + path);
}

}  // namespace hsm::pipeline
