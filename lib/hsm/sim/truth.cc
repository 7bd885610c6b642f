#include "hsm/sim/truth.h"

#include "hsm/sim/records.h"

namespace hsm::sim {

std::optional<Segment> SegmentAt(const PersonDay& d, double sod) {
  if (d.absent) return std::nullopt;
  for (const Segment& s : d.segments)
    if (sod >= s.from_s && sod < s.to_s) return s;
  return std::nullopt;
}

int PersonAt(const std::vector<PersonDay>& people, int psl, double sod, int* context) {
  for (size_t p = 0; p < people.size(); ++p) {
    auto s = SegmentAt(people[p], sod);
    if (s && s->psl == psl) {
      if (context) *context = s->context;
      return static_cast<int>(p);
    }
  }
  return -1;
}

Json TruthRecord(const World& w, const std::vector<PersonDay>& people, int day, double t,
                 double sod) {
  Json out = Json::array();
  for (size_t p = 0; p < people.size(); ++p) {
    auto s = SegmentAt(people[p], sod);
    Json j = {{"person", w.people[p].name}};
    if (s) {
      j["psl"] = w.psls[s->psl].name;
      j["context"] = w.labels.name(s->context);
    } else {
      j["psl"] = nullptr;
      j["context"] = "away";
    }
    out.push_back(j);
  }
  return {{"t", t}, {"day", day}, {"time", HhMm(sod)}, {"people", out}};
}

}  // namespace hsm::sim
