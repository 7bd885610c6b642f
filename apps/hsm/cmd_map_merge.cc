// hsm map-merge: one map from several robots' map files of the same places and options.
#include "common.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/mapping/map_file.h"

namespace hsm::app {

void RegisterMapMerge(CLI::App& app) {
  struct Flags {
    CommonFlags common;
    std::vector<std::string> maps;
  };
  static Flags flags;  // outlives parsing: the callbacks run inside app.parse()
  auto* f = &flags;
  CLI::App* c = AddCommand(
      &app, "map-merge",
      "Merge several robots' map files into one map.\n"
      "The files must come from map-replay with the same places and options (e.g. one per\n"
      "robot). Historical maps merge per cell and slot (Dirichlet: counts add; Bayes: the\n"
      "normalised product), the Instant map keeps each cell's most recent estimate.\n\n"
      "Example:\n"
      "  hsm map-merge out/robot1/maps.json out/robot2/maps.json --out out/merged");
  AddCommonFlags(c, &f->common, "out/map-merge", 0);
  c->add_option("maps", f->maps, "two or more maps.json")
      ->required()
      ->expected(2, 1000)
      ->check(CLI::ExistingFile);
  c->callback([f] {
    SetQuiet(f->common.quiet);
    mapping::LoadedMaps base = mapping::ReadMapFile(f->maps[0]);
    const Json base_places = mapping::PlacesToJson(base.places);
    for (size_t i = 1; i < f->maps.size(); ++i) {
      mapping::LoadedMaps other = mapping::ReadMapFile(f->maps[i]);
      HSM_CHECK(other.options.ToJson() == base.options.ToJson(), DataError, f->maps[i],
                ": its mapping options differ from ", f->maps[0], "'s");
      HSM_CHECK(mapping::PlacesToJson(other.places) == base_places, DataError, f->maps[i],
                ": its places differ from ", f->maps[0], "'s");
      mapping::MergeMaps(*other.mapper, base.mapper.get());
      base.stats.Add(other.stats);
    }
    MakeDirs(f->common.out);
    WriteJsonFile(JoinPath(f->common.out, "maps.json"),
                  mapping::MapsToJson(*base.mapper, base.places, base.stats, base.occupancy_yaml),
                  false);
    WriteProvenance(f->common.out, {{"mapping", base.options.ToJson()}, {"merged", f->maps}});
    LogInfo("merged " + std::to_string(f->maps.size()) + " maps into " +
            JoinPath(f->common.out, "maps.json"));
  });
}

}  // namespace hsm::app
