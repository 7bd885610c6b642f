#include "hsm/pipeline/map_query.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <regex>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/core/time.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/mapping/map_file.h"
#include "hsm/viz/render.h"

namespace hsm::pipeline {
namespace {

// Seconds, "day D HH:MM" or "HH:MM" (on the day of `now`).
double ParseTime(const std::string& s, double now) {
  std::smatch m;
  static const std::regex kDay(R"(^\s*day\s+(-?\d+)\s+(\d{1,2}):(\d{2})\s*$)");
  static const std::regex kClock(R"(^\s*(\d{1,2}):(\d{2})\s*$)");
  auto clock = [&](const std::string& hh, const std::string& mm) {
    const int h = std::stoi(hh), mi = std::stoi(mm);
    HSM_CHECK(h < 24 && mi < 60, UsageError, "--time '", s, "': ", hh, ":", mm,
              " is not a time of day (00:00 to 23:59)");
    return h * 3600.0 + mi * 60.0;
  };
  if (std::regex_match(s, m, kDay)) {
    const std::string day = m[1];
    HSM_CHECK(day.size() <= 9, UsageError, "--time '", s, "': day ", day, " is out of range");
    return std::stoll(day) * kSecondsPerDay + clock(m[2], m[3]);
  }
  if (std::regex_match(s, m, kClock))
    return std::floor(now / kSecondsPerDay) * kSecondsPerDay + clock(m[1], m[2]);
  char* end = nullptr;
  const double t = std::strtod(s.c_str(), &end);
  HSM_CHECK(!s.empty() && end && *end == '\0' && std::isfinite(t), UsageError, "--time '", s,
            "': expected seconds, 'day D HH:MM' or 'HH:MM'");
  return t;
}

Json DistJson(const LabelSet& labels, const std::vector<double>& p) {
  Json j = Json::object();
  for (int i = 0; i < labels.size(); ++i) j[labels.name(i)] = p[i];
  return j;
}

}  // namespace

void RunMapQuery(const MapQueryOptions& f) {
  mapping::LoadedMaps m = mapping::ReadMapFile(f.maps);
  const LabelSet& labels = m.options.labels;
  const double t = f.time.empty() ? m.stats.last_t : ParseTime(f.time, m.stats.last_t);
  HSM_CHECK(f.steps >= 0, UsageError, "--steps must be >= 0");
  // The slot visit still pending at the map's end is history for any other slot: commit it
  // unless the query falls in that very slot.
  m.mapper->Advance(t);
  std::vector<grid::CellId> cells;
  if (f.places.empty()) {
    cells = m.mapper->KnownCells();
  } else {
    for (const auto& name : f.places) {
      auto c = m.places.Find(name);
      HSM_CHECK(c.has_value(), UsageError, "--place '", name, "' is not a place of ", f.maps);
      cells.push_back(*c);
    }
  }
  const int k = labels.size();
  Json out = JsonHeader("query", 1);
  out["maps"] = f.maps;
  out["t"] = t;
  out["time"] = FormatDayTime(t);
  Json results = Json::array();
  std::vector<double> p(k);
  for (grid::CellId c : cells) {
    Json r = {{"place", m.places.Name(c)}};
    if (!m.mapper->Estimate(c, t, p)) {
      r["information"] = false;
      results.push_back(r);
      continue;
    }
    r["information"] = true;
    r["distribution"] = DistJson(labels, p);
    r["most_likely"] = labels.name(Argmax(p));
    r["entropy_nats"] = Entropy(p);
    Json priors = Json::object();
    std::vector<double> pr(k);
    Json rhythms = Json::object();
    for (const auto& h : m.mapper->historical()) {
      if (h.Prior(c, t, pr)) priors[h.PriorLabel(t)] = DistJson(labels, pr);
      if (h.SpectralOrder(c) >= 0)
        rhythms[h.periodicity().name()] = {{"components", h.SpectralOrder(c)},
                                           {"periods", mapping::PeaksToJson(h.Peaks(&c, 4))}};
    }
    r["historical_priors"] = priors;
    if (!rhythms.empty()) r["rhythms"] = rhythms;
    Json pred = Json::array();
    for (int i = 1; i <= f.steps; ++i) {
      m.mapper->Predict(c, t, i, p);
      pred.push_back({{"step", i},
                      {"t", t + i * m.options.fusion.step_s},
                      {"distribution", DistJson(labels, p)},
                      {"most_likely", labels.name(Argmax(p))},
                      {"entropy_nats", Entropy(p)}});
    }
    if (f.steps > 0) r["prediction"] = pred;
    results.push_back(r);
  }
  out["results"] = results;
  if (!f.png.empty()) {
    const std::string yaml = f.map_yaml.empty() ? m.occupancy_yaml : f.map_yaml;
    HSM_CHECK(!yaml.empty(), UsageError, "--png needs the occupancy map: ", f.maps,
              " names none, give --map");
    HSM_CHECK(m.places.kind() == grid::PlaceSet::Kind::kGrid, UsageError, "--png draws grid maps; ",
              f.maps, " holds named places");
    viz::RenderGridMap(*m.mapper, m.places, grid::LoadOccupancyGrid(yaml), t, f.png);
  }
  if (f.json) {
    std::cout << out.dump(1) << "\n";
    return;
  }
  std::printf("%s at %s (t = %.0f s)\n", f.maps.c_str(), FormatDayTime(t).c_str(), t);
  for (const auto& r : results) {
    if (!r["information"].get<bool>()) {
      std::printf("  %-20s no information\n", r["place"].get<std::string>().c_str());
      continue;
    }
    std::printf("  %-20s %-14s H=%.3f  ", r["place"].get<std::string>().c_str(),
                r["most_likely"].get<std::string>().c_str(), r["entropy_nats"].get<double>());
    for (int i = 0; i < k; ++i)
      std::printf(" %s %.3f", labels.name(i).c_str(),
                  r["distribution"][labels.name(i)].get<double>());
    std::printf("\n");
    if (r.contains("prediction"))
      for (const auto& pj : r["prediction"])
        std::printf("    +%d step(s): %-14s H=%.3f\n", pj["step"].get<int>(),
                    pj["most_likely"].get<std::string>().c_str(), pj["entropy_nats"].get<double>());
  }
}

}  // namespace hsm::pipeline
