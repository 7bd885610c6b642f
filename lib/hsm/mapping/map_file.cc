#include "hsm/mapping/map_file.h"

#include "hsm/core/binary_json.h"
#include "hsm/core/error.h"

namespace hsm::mapping {

Json PlacesToJson(const grid::PlaceSet& places) {
  if (places.kind() == grid::PlaceSet::Kind::kGrid)
    return {{"kind", "grid"},
            {"origin", {places.origin().x(), places.origin().y()}},
            {"resolution", places.resolution()},
            {"width", places.width()},
            {"height", places.height()}};
  Json list = Json::array();
  for (CellId c = 0; c < places.size(); ++c) {
    const auto& p = places.place(c);
    Json pj = {{"name", p.name}};
    if (p.pose) pj["pose"] = {p.pose->x, p.pose->y, p.pose->theta};
    if (!p.polygon.empty()) {
      Json poly = Json::array();
      for (const auto& v : p.polygon) poly.push_back({v.x(), v.y()});
      pj["polygon"] = poly;
    }
    list.push_back(pj);
  }
  return {{"kind", "named"}, {"places", list}};
}

grid::PlaceSet PlacesFromJson(const Json& j, const std::string& where) {
  try {
    const std::string kind = j.at("kind").get<std::string>();
    if (kind == "grid") {
      const auto o = j.at("origin").get<std::vector<double>>();
      HSM_CHECK(o.size() == 2, DataError, where, ": places.origin needs [x, y]");
      return grid::PlaceSet::Grid(Eigen::Vector2d(o[0], o[1]), j.at("resolution").get<double>(),
                                  j.at("width").get<int>(), j.at("height").get<int>());
    }
    HSM_CHECK(kind == "named", DataError, where, ": places.kind must be grid or named");
    std::vector<grid::Place> list;
    for (const auto& pj : j.at("places")) {
      grid::Place p;
      p.name = pj.at("name").get<std::string>();
      if (pj.contains("pose")) {
        const auto v = pj["pose"].get<std::vector<double>>();
        HSM_CHECK(v.size() == 3, DataError, where, ": place pose needs [x, y, theta]");
        p.pose = geometry::Pose2{v[0], v[1], v[2]};
      }
      if (pj.contains("polygon"))
        for (const auto& v : pj["polygon"])
          p.polygon.emplace_back(v.at(0).get<double>(), v.at(1).get<double>());
      list.push_back(std::move(p));
    }
    return grid::PlaceSet::Named(std::move(list));
  } catch (const Json::exception& e) {
    throw DataError(where + ": bad places: " + e.what());
  } catch (const ConfigError& e) {
    throw DataError(where + ": bad places: " + e.what());
  }
}

Json MapsToJson(const ContextMapper& mapper, const grid::PlaceSet& places, const ReplayStats& stats,
                const std::string& occupancy_yaml, bool packed) {
  Json j = JsonHeader("maps", kMapFileVersion);
  j["options"] = mapper.options().ToJson();
  j["places"] = PlacesToJson(places);
  if (!occupancy_yaml.empty()) j["occupancy_map"] = occupancy_yaml;
  j["replay"] = stats.ToJson();
  j["replay"]["log_loss_sum"] = stats.log_loss;
  j["replay"]["log_evidence_sum"] = stats.log_evidence;
  auto name = [&](CellId c) { return places.Name(c); };
  Json cells = Json::object();
  const auto& inst = mapper.instant();
  for (CellId c : inst.Cells()) {
    const double* p = inst.Get(c);
    cells[name(c)] = {{"state_t", inst.state_time(c)},
                      {"fused_t", inst.fused_time(c)},
                      {"p", std::vector<double>(p, p + mapper.k())}};
  }
  j["instant"] = {{"cells", cells}};
  Json hist = Json::array();
  for (const auto& h : mapper.historical()) hist.push_back(h.ToJson(name, packed));
  j["historical"] = hist;
  if (mapper.candidates() > 1) j["model_choice"] = mapper.ModelChoiceToJson(name);
  return j;
}

bool IsBinaryMapPath(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".hsmb") == 0;
}

void WriteMapFile(const std::string& path, const ContextMapper& mapper,
                  const grid::PlaceSet& places, const ReplayStats& stats,
                  const std::string& occupancy_yaml) {
  if (IsBinaryMapPath(path)) {
    WriteBinaryJsonFile(path, MapsToJson(mapper, places, stats, occupancy_yaml, true));
  } else {
    WriteJsonFile(path, MapsToJson(mapper, places, stats, occupancy_yaml), false);
  }
}

void MergeMaps(const ContextMapper& from, ContextMapper* into) {
  HSM_CHECK(from.historical().size() == into->historical().size(), ConfigError,
            "cannot merge maps with different periodicities");
  for (size_t i = 0; i < from.historical().size(); ++i) {
    // Pending slot visits are committed first so no evidence is lost in the merge.
    HistoricalMap h = from.historical()[i];
    h.FlushAll();
    into->historical()[i].FlushAll();
    into->historical()[i].Merge(h);
  }
  into->instant().MergeNewer(from.instant());
  into->MergeModelChoice(from);
}

LoadedMaps ReadMapFile(const std::string& path) {
  Json j = ReadJsonOrBinaryFile(path);
  CheckJsonFormat(j, "maps", kMapFileVersion, path);
  LoadedMaps out;
  try {
    out.options = MappingOptionsFromJson(j.at("options"), path);
    out.places = PlacesFromJson(j.at("places"), path);
    out.occupancy_yaml = j.value("occupancy_map", "");
  } catch (const ConfigError& e) {
    throw DataError(path + ": bad options: " + e.what());
  } catch (const Json::exception& e) {
    throw DataError(path + ": bad map file: " + e.what());
  }
  out.mapper = std::make_unique<ContextMapper>(out.options);
  auto id = [&](const std::string& n) {
    auto c = out.places.Find(n);
    HSM_CHECK(c.has_value(), DataError, path, ": map names unknown place '", n, "'");
    return *c;
  };
  const int k = out.mapper->k();
  try {
    const auto& r = j.at("replay");
    out.stats.records = r.at("records").get<long long>();
    out.stats.fusions = r.at("fusions").get<long long>();
    out.stats.scored = r.at("scored").get<long long>();
    out.stats.correct = r.at("correct").get<long long>();
    // The exact sum (the mean alone would not give it back bit for bit).
    out.stats.log_loss = r.at("log_loss_sum").get<double>();
    out.stats.log_evidence = r.value("log_evidence_sum", 0.0);
    out.stats.first_t = r.at("first_t").get<double>();
    out.stats.last_t = r.at("last_t").get<double>();
    for (const auto& [cname, cj] : j.at("instant").at("cells").items()) {
      const auto p = cj.at("p").get<std::vector<double>>();
      HSM_CHECK(static_cast<int>(p.size()) == k, DataError, path, ": instant cell ", cname, " has ",
                p.size(), " values, expected ", k);
      out.mapper->instant().Set(id(cname), p, cj.at("state_t").get<double>(),
                                cj.at("fused_t").get<double>());
    }
    const auto& hj = j.at("historical");
    HSM_CHECK(hj.size() == out.mapper->historical().size(), DataError, path, ": file has ",
              hj.size(), " historical maps, options name ", out.mapper->historical().size());
    for (size_t i = 0; i < hj.size(); ++i) out.mapper->historical()[i].FromJson(hj[i], id, path);
    out.mapper->ModelChoiceFromJson(j.contains("model_choice") ? j.at("model_choice") : Json(), id,
                                    path);
  } catch (const Json::exception& e) {
    throw DataError(path + ": bad map file: " + e.what());
  }
  return out;
}

}  // namespace hsm::mapping
