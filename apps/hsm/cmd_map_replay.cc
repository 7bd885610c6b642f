// hsm map-replay: builds the Instant and Historical context maps from an observation log or an
// activity timeline.
#include "common.h"
#include "hsm/pipeline/map_replay.h"

namespace hsm::app {

void RegisterMapReplay(CLI::App& app) {
  static pipeline::MapReplayOptions
      flags;  // outlives parsing: the callbacks run inside app.parse()
  auto* f = &flags;
  CLI::App* c = AddCommand(
      &app, "map-replay",
      "Replay observations into the Instant and Historical context maps (thesis ch. 3).\n\n"
      "Inputs (one of):\n"
      "  --log FILE...   hsm observation logs (JSON Lines; schema in docs/formats.md):\n"
      "                  {\"t\": 60, \"robot\": \"r1\", \"place\": \"Kitchen\", \"evidence\":\n"
      "                   [{\"source\": \"S\", \"dist\": [..K..]}, {\"source\": \"H\", \"value\": "
      "0.4}],\n"
      "                   \"truth\": \"relaxed\"}\n"
      "                  or {\"t\", \"pose\": {x,y,theta}, \"fov\": {angle, range}, \"people\":\n"
      "                   [{x, y, evidence, truth}]} with --map for field of view and line of "
      "sight\n"
      "  --timeline DIR  an ECAI-2016 activity timeline (activity.min, location.min, *.names);\n"
      "                  places = locations, evidence from a simulated classifier\n"
      "Cells: --places YAML (named places), else --map grid cells of --cell-size, else the\n"
      "place names found in the logs. Outputs in --out: maps.json (resumable), replay.json,\n"
      "maps.png (grid maps), snapshots/ (--snapshot-every), effective-config.json, VERSION.\n"
      "A replay is sequential: each record depends on the maps so far.\n\n"
      "Examples:\n"
      "  hsm map-replay --timeline $HSM_DATA/timelines/aruba --out out/aruba\n"
      "  hsm map-replay --log day1.jsonl --map office.yaml --cell-size 0.5 --out out/office\n"
      "  hsm map-replay --log day2.jsonl --resume out/office/maps.json --out out/office2");
  AddCommonFlags(c, &f->run, "out/map-replay", kConfigFlag | kSeedFlag);
  c->add_option("--log", f->logs, "observation log(s), replayed in order")
      ->check(CLI::ExistingFile);
  c->add_option("--timeline", f->timeline, "activity timeline folder")
      ->check(CLI::ExistingDirectory);
  c->add_option("--map", f->map_yaml, "occupancy grid (ROS map_server YAML)")
      ->check(CLI::ExistingFile);
  c->add_option("--places", f->places_yaml, "named places YAML: places: [{name, pose: [x,y,th]}]")
      ->check(CLI::ExistingFile);
  c->add_option("--cell-size", f->cell_size_m, "grid map cell size, metres")->capture_default_str();
  c->add_option("--mapping", f->mapping, "timeline label mapping YAML (datasets/...)")
      ->check(CLI::ExistingFile);
  c->add_option("--classifier", f->classifier,
                "timeline's simulated classifier: diagonal d, 'matrix' or a matrix file")
      ->capture_default_str();
  c->add_option("--classifier-mode", f->classifier_mode, "row or sampled")->capture_default_str();
  c->add_option("--resume", f->resume, "continue from maps written by map-replay (.json, .hsmb)")
      ->check(CLI::ExistingFile);
  c->add_option("--snapshot-every", f->snapshot_every, "write maps every N records (0: never)")
      ->capture_default_str();
  AddMapFormatFlag(c, &f->map_format);
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunMapReplay(*f); });
}

}  // namespace hsm::app
