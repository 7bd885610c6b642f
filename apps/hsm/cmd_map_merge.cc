// hsm map-merge: one map from several robots' map files of the same places and options.
#include "common.h"
#include "hsm/pipeline/map_merge.h"

namespace hsm::app {

void RegisterMapMerge(CLI::App& app) {
  static pipeline::MapMergeOptions flags;  // outlives parsing: the callbacks run inside app.parse()
  auto* f = &flags;
  CLI::App* c = AddCommand(
      &app, "map-merge",
      "Merge several robots' map files into one map.\n"
      "The files must come from map-replay with the same places and options (e.g. one per\n"
      "robot). Historical maps merge per cell and slot (Dirichlet: counts add; Bayes: the\n"
      "normalised product), the Instant map keeps each cell's most recent estimate. Reads\n"
      "JSON (maps.json) and binary (maps.hsmb) files; one file alone is copied, so\n"
      "--map-format converts it.\n\n"
      "Examples:\n"
      "  hsm map-merge out/robot1/maps.json out/robot2/maps.json --out out/merged\n"
      "  hsm map-merge out/office/maps.json --map-format binary --out out/office-bin");
  AddCommonFlags(c, &f->run, "out/map-merge", 0);
  c->add_option("maps", f->maps, "map files (maps.json or maps.hsmb)")
      ->required()
      ->expected(1, 1000)
      ->check(CLI::ExistingFile);
  AddMapFormatFlag(c, &f->map_format);
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunMapMerge(*f); });
}

}  // namespace hsm::app
