// hsm map-query: the context distribution of a place at a time, from a map file.
#include "common.h"
#include "hsm/pipeline/map_query.h"

namespace hsm::app {

void RegisterMapQuery(CLI::App& app) {
  static pipeline::MapQueryOptions flags;  // outlives parsing: the callbacks run inside app.parse()
  auto* f = &flags;
  CLI::App* c =
      AddCommand(&app, "map-query",
                 "Context distribution of places at a time, from a map file.\n"
                 "Reads the maps written by map-replay (maps.json or maps.hsmb): the Instant map "
                 "predicted to that time "
                 "(eq. 2.16) fused with the historical priors.\n\n"
                 "Examples:\n"
                 "  hsm map-query out/aruba/maps.json --place Living_Room --time 'day 100 20:30'\n"
                 "  hsm map-query out/office/maps.json --time 14:00 --steps 3 --json");
  c->add_option("maps", f->maps, "map file of map-replay (maps.json or maps.hsmb)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--place", f->places, "place name(s) or grid cells 'ix,iy' (default: all known)");
  c->add_option("--time", f->time,
                "seconds, 'day D HH:MM' or 'HH:MM' (default: the map's last observation)");
  c->add_option("--steps", f->steps, "also predict N transition steps ahead")
      ->capture_default_str();
  c->add_flag("--json", f->json, "print JSON (format hsm.query) instead of text");
  c->add_option("--png", f->png, "also draw the grid map at --time to this PNG");
  c->add_option("--map", f->map_yaml, "occupancy map for --png (default: the one in the file)")
      ->check(CLI::ExistingFile);
  c->callback([f] { pipeline::RunMapQuery(*f); });
}

}  // namespace hsm::app
