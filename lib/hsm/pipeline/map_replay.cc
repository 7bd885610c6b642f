#include "hsm/pipeline/map_replay.h"

#include <algorithm>
#include <memory>
#include <optional>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/grid/places.h"
#include "hsm/io/observation_log.h"
#include "hsm/io/timeline.h"
#include "hsm/mapping/map_file.h"
#include "hsm/mapping/replay.h"
#include "hsm/viz/render.h"

namespace hsm::pipeline {

void RunMapReplay(const MapReplayOptions& f) {
  SetQuiet(f.run.quiet);
  HSM_CHECK(f.logs.empty() != f.timeline.empty(), UsageError,
            "give either --log FILE... or --timeline DIR");
  HSM_CHECK(f.resume.empty() || f.run.config.empty(), UsageError,
            "--resume continues with the options stored in the map file; drop --config");
  HSM_CHECK(f.cell_size_m > 0, UsageError, "--cell-size must be > 0");
  const std::string ext = MapFileExtension(f.map_format);

  std::optional<io::Timeline> tl;
  std::optional<io::LabelMapping> lm;
  if (!f.timeline.empty()) {
    tl = io::LoadTimeline(f.timeline);
    if (!f.mapping.empty()) lm = io::LoadLabelMapping(f.mapping, tl->activity_names);
  }
  std::optional<grid::OccupancyGrid> occ;
  std::string occ_yaml = f.map_yaml;
  mapping::MappingOptions options;
  grid::PlaceSet places;
  std::unique_ptr<mapping::ContextMapper> mapper;
  mapping::ReplayStats previous;
  bool resumed = false;
  if (!f.resume.empty()) {
    mapping::LoadedMaps m = mapping::ReadMapFile(f.resume);
    options = m.options;
    places = std::move(m.places);
    mapper = std::move(m.mapper);
    previous = m.stats;
    resumed = true;
    if (occ_yaml.empty()) occ_yaml = m.occupancy_yaml;
  } else {
    Config cfg = LoadConfig(f.run);
    std::optional<LabelSet> data_labels;
    if (tl) data_labels = lm ? lm->to : LabelSet(tl->activity_names);
    options = mapping::ReadMappingOptions(cfg.Child("mapping"), ConfigDir(f.run),
                                          data_labels ? &*data_labels : nullptr);
    cfg.Finish();
  }
  if (!occ_yaml.empty()) occ = grid::LoadOccupancyGrid(occ_yaml);
  if (tl) {
    // A timeline's cells are its locations and its labels the dataset's (or the mapping's).
    LabelSet labels = lm ? lm->to : LabelSet(tl->activity_names);
    if (resumed) {
      HSM_CHECK(options.labels == labels, DataError, f.resume,
                ": the map's labels differ from the timeline's");
    } else {
      places = grid::PlaceSet::Named(tl->location_names);
    }
  } else if (!resumed) {
    if (!f.places_yaml.empty()) {
      places = grid::LoadPlaces(f.places_yaml);
    } else if (occ) {
      places = grid::PlaceSet::Grid(*occ, f.cell_size_m);
    } else {
      // Named places in order of first appearance in the logs.
      std::vector<std::string> names;
      for (const auto& path : f.logs) {
        io::ObservationLogReader r(path, options.labels);
        io::Observation o;
        while (r.Next(&o)) {
          HSM_CHECK(o.place.has_value(), DataError, Where(path, o.line),
                    "a pose record needs --map (and optionally --places)");
          if (std::find(names.begin(), names.end(), *o.place) == names.end())
            names.push_back(*o.place);
        }
      }
      HSM_CHECK(!names.empty(), DataError, f.logs.front(), ": no observations");
      places = grid::PlaceSet::Named(names);
    }
  }
  if (!mapper) mapper = std::make_unique<mapping::ContextMapper>(options);

  const std::string out = f.run.out;
  mapping::Replayer replayer(mapper.get(), &places, occ ? &*occ : nullptr);
  if (resumed) replayer.Resume(previous);
  long long since_snapshot = 0;
  std::string last_snapshot;
  auto maybe_snapshot = [&] {
    if (f.snapshot_every <= 0 || ++since_snapshot < f.snapshot_every) return;
    since_snapshot = 0;
    MakeDirs(JoinPath(out, "snapshots"));
    last_snapshot =
        JoinPath(out, "snapshots/maps-" + std::to_string(replayer.stats().records) + ext);
    mapping::WriteMapFile(last_snapshot, *mapper, places, replayer.stats(), occ_yaml);
  };
  try {
    if (tl) {
      mapping::SimulatedClassifier clf =
          mapping::SimulatedClassifier::FromSpec(f.classifier, options.labels.size(), f.timeline);
      HSM_CHECK(f.classifier_mode == "row" || f.classifier_mode == "sampled", UsageError,
                "--classifier-mode must be row or sampled");
      clf.mode = f.classifier_mode == "row" ? mapping::SimulatedClassifier::Mode::kRow
                                            : mapping::SimulatedClassifier::Mode::kSampled;
      mapping::ReplayTimeline(*tl, lm ? &*lm : nullptr, clf, f.run.seed, &replayer, true,
                              maybe_snapshot);
    } else {
      for (const auto& path : f.logs) {
        io::ObservationLogReader reader(path, options.labels);
        Progress bar("map-replay " + path, 0);
        io::Observation o;
        while (reader.Next(&o)) {
          replayer.Apply(o, path);
          if ((replayer.stats().records & 1023) == 0) bar.Update(replayer.stats().records);
          maybe_snapshot();
        }
      }
    }
  } catch (const Error&) {
    if (!last_snapshot.empty())
      LogWarning("the replay failed; its last snapshot " + last_snapshot +
                 " is complete and resumes with --resume");
    throw;
  }
  HSM_CHECK(replayer.stats().records > previous.records, DataError,
            tl ? f.timeline : f.logs.front(), ": no observation records to replay");
  const mapping::ReplayStats& st = replayer.stats();
  MakeDirs(out);  // only now: a failed replay leaves no output folder behind
  mapping::WriteMapFile(JoinPath(out, "maps" + ext), *mapper, places, st, occ_yaml);
  Json summary = JsonHeader("replay", 1);
  summary["stats"] = st.ToJson();
  summary["cells_with_instant_estimate"] = mapper->instant().size();
  Json hist = Json::array();
  for (const auto& h : mapper->historical()) {
    hist.push_back({{"periodicity", h.periodicity().name()},
                    {"slots", h.periodicity().num_slots()},
                    {"observed_cells", h.observed_cells()},
                    {"slots_with_information", h.slot_count()},
                    {"bytes_per_observed_cell", h.BytesPerObservedCell()}});
    if (h.periodicity().options().spectral())
      hist.back()["periods"] = mapping::PeaksToJson(h.Peaks(nullptr, 8));
  }
  summary["historical"] = hist;
  summary["instant_bytes_per_observed_cell"] = mapper->instant().BytesPerObservedCell();
  if (mapper->candidates() > 1) {
    // The model each place chose (its largest weight); maps.json has every place's weights.
    const Json mc = mapper->ModelChoiceToJson([&](mapping::CellId c) { return places.Name(c); },
                                              /*with_state=*/false);
    Json count = Json::object();
    for (const auto& [place, cell] : mc["cells"].items()) {
      const std::string chosen = cell["chosen"];
      count[chosen] = count.value(chosen, 0) + 1;
    }
    summary["model_choice"] = {{"candidates", mc["candidates"]},
                               {"dataset_weights", mc["dataset_weights"]},
                               {"places_by_chosen_model", count}};
    LogInfo("model choice: places by chosen model " + count.dump());
  }
  WriteJsonFile(JoinPath(out, "replay.json"), summary);
  if (occ && places.kind() == grid::PlaceSet::Kind::kGrid)
    viz::RenderGridMap(*mapper, places, *occ, st.last_t, JoinPath(out, "maps.png"));
  WriteProvenance(out, {{"mapping", options.ToJson()},
                        {"logs", f.logs},
                        {"timeline", f.timeline},
                        {"label_mapping", f.mapping},
                        {"map", occ_yaml},
                        {"resume", f.resume},
                        {"seed", f.run.seed}});
  LogInfo("replayed " + std::to_string(st.records) + " records, " + std::to_string(st.fusions) +
          " fusions" +
          (st.scored ? ", argmax accuracy against ground truth " +
                           std::to_string(static_cast<double>(st.correct) / st.scored)
                     : std::string()));
  LogInfo("maps: " + JoinPath(out, "maps" + ext) + ", summary: " + JoinPath(out, "replay.json") +
          (occ && places.kind() == grid::PlaceSet::Kind::kGrid
               ? ", picture: " + JoinPath(out, "maps.png")
               : std::string()));
}

}  // namespace hsm::pipeline
