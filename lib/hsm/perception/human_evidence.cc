#include "hsm/perception/human_evidence.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "hsm/core/error.h"
#include "hsm/grid/ray.h"

namespace hsm::perception {
namespace {

bool InSight(const grid::OccupancyGrid* occ, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
             bool unknown_blocks) {
  return occ == nullptr || grid::LineOfSight(*occ, a, b, unknown_blocks);
}

geometry::Party AsParty(const ScenePerson& p) { return {p.x, p.y, p.theta}; }

}  // namespace

void HumanEvidenceOptions::Check() const {
  proximity.Check();
  line_cover.Check();
  HSM_CHECK(nearby_radius_m > 0 && !std::isnan(nearby_radius_m), ConfigError,
            "human_evidence.nearby_radius_m must be > 0 metres (got ", nearby_radius_m, ")");
  HSM_CHECK(std::isfinite(object_support_m) && object_support_m >= 0, ConfigError,
            "human_evidence.object_support_m must be >= 0 metres (got ", object_support_m, ")");
  HSM_CHECK(!mprox_source.empty() && !ord_source.empty() && mprox_source != ord_source, ConfigError,
            "human_evidence.sources: mprox and ord need two different names");
}

Json HumanEvidenceOptions::ToJson() const {
  return {
      {"nearby_radius_m", std::isfinite(nearby_radius_m) ? Json(nearby_radius_m) : Json("inf")},
      {"unknown_blocks", unknown_blocks},
      {"object_support_m", object_support_m},
      {"proximity", {{"sigma_d_m", proximity.sigma_d_m}, {"sigma_a_rad", proximity.sigma_a_rad}}},
      {"line_cover",
       {{"tolerance_m", line_cover.tolerance_m},
        {"exact_max_people", line_cover.exact_max_people},
        {"node_limit", line_cover.node_limit}}},
      {"sources",
       {{"mprox", mprox_source}, {"ord", ord_source}, {"object_prefix", object_source_prefix}}}};
}

std::vector<PersonEvidence> ComputeHumanEvidence(const std::vector<ScenePerson>& people,
                                                 const std::vector<SceneObject>& objects,
                                                 const grid::OccupancyGrid* occupancy,
                                                 const HumanEvidenceOptions& o) {
  std::set<std::string> ids;
  for (size_t i = 0; i < people.size(); ++i) {
    const ScenePerson& p = people[i];
    HSM_CHECK(std::isfinite(p.x) && std::isfinite(p.y) && (!p.theta || std::isfinite(*p.theta)),
              DataError, "person ", i, " ('", p.id, "') has a non-finite position or heading");
    HSM_CHECK(p.id.empty() || ids.insert(p.id).second, DataError, "person id '", p.id,
              "' appears twice in one frame");
  }
  for (size_t j = 0; j < objects.size(); ++j) {
    const SceneObject& b = objects[j];
    HSM_CHECK(std::isfinite(b.x) && std::isfinite(b.y) && (!b.theta || std::isfinite(*b.theta)),
              DataError, "object ", j, " ('", b.cls, "') has a non-finite position or heading");
  }
  const double r2 = o.nearby_radius_m * o.nearby_radius_m;
  std::set<std::string> classes;
  for (const auto& b : objects) classes.insert(b.cls);
  std::vector<PersonEvidence> out(people.size());
  std::vector<geometry::Party> nr;
  std::vector<Eigen::Vector2d> nr_points;
  // People whose nearby regions hold the same people share mprox and the line cover.
  std::map<std::vector<int>, size_t> done;
  std::vector<int> members;
  for (size_t i = 0; i < people.size(); ++i) {
    const Eigen::Vector2d c(people[i].x, people[i].y);
    // NR(x, y, R) of eq. 2.1 around the person: within R and in line of sight.
    nr.clear();
    nr_points.clear();
    members.clear();
    for (size_t j = 0; j < people.size(); ++j) {
      const Eigen::Vector2d q(people[j].x, people[j].y);
      if (j != i && ((q - c).squaredNorm() > r2 || !InSight(occupancy, c, q, o.unknown_blocks)))
        continue;
      nr.push_back(AsParty(people[j]));
      nr_points.push_back(q);
      members.push_back(static_cast<int>(j));
    }
    PersonEvidence& e = out[i];
    auto [it, fresh] = done.emplace(members, i);
    if (fresh) {
      e.nearby = static_cast<int>(nr.size());
      e.mprox = geometry::MeanProximity(nr, o.proximity);  // eq. 2.14
      const geometry::LineCover cover = geometry::MinLineCover(nr_points, o.line_cover);
      e.lines = cover.n_lines;
      e.exact = cover.exact;
      e.ord = geometry::Orderliness(e.nearby, e.lines);  // eq. 2.15
    } else {
      e = out[it->second];
    }
    e.max_prox = 0;
    const geometry::Party self = AsParty(people[i]);
    for (size_t j = 0; j < people.size(); ++j)
      if (j != i && std::find(members.begin(), members.end(), static_cast<int>(j)) != members.end())
        e.max_prox =
            std::max(e.max_prox, geometry::Proximity(self, AsParty(people[j]), o.proximity));
    for (const auto& cls : classes) e.objects[cls] = 0.0;
    for (const auto& b : objects) {  // eq. 2.12
      const Eigen::Vector2d q(b.x, b.y);
      if ((q - c).squaredNorm() > r2 ||
          (occupancy &&
           !grid::LineOfSightToObject(*occupancy, c, q, o.object_support_m, o.unknown_blocks)))
        continue;
      double best = 0;
      for (const auto& p : nr)
        best =
            std::max(best, geometry::Proximity(p, geometry::Party{b.x, b.y, b.theta}, o.proximity));
      e.objects[b.cls] += best;
    }
  }
  return out;
}

LogisticModel ObjectContextTable::ToLogistic(const LabelSet& labels,
                                             const std::string& prefix) const {
  LogisticModel m(labels.size());
  for (const auto& [name, entry] : classes) {
    LogisticParams p;
    p.w.assign(labels.size(), 0.0);
    p.b.assign(labels.size(), threshold);
    for (const auto& ctx : entry.contexts) {
      const auto i = labels.Find(ctx);
      HSM_CHECK(i.has_value(), ConfigError, "object_contexts.classes.", name, ": context '", ctx,
                "' is not in the label set");
      p.w[*i] = slope;
    }
    m.Set(prefix + name, std::move(p));
  }
  return m;
}

ObjectContextTable ObjectContextTable::Thesis() {
  ObjectContextTable t;
  const std::vector<std::string> work{"concentrating", "tired"};
  for (const char* c : {"meeting_table", "desk", "cubicle", "calculator", "notebook", "binder"})
    t.classes[c] = {work, false};
  for (const char* c : {"projector_screen", "monitor", "laptop", "keyboard"})
    t.classes[c] = {work, true};
  t.classes["desk"].detected_as = {"table"};
  t.classes["sofa"] = {{"relaxed", "social"}, false};
  t.classes["fruit"] = {{"relaxed"}, false, {"apple", "banana"}};
  t.classes["drink"] = {{"relaxed", "social"}, false, {"can", "cup", "mug", "bottle"}};
  return t;
}

std::optional<std::string> ObjectContextTable::ClassOf(const std::string& detected) const {
  if (classes.count(detected)) return detected;
  for (const auto& [name, e] : classes) {
    if (std::find(e.detected_as.begin(), e.detected_as.end(), detected) != e.detected_as.end()) {
      return name;
    }
  }
  return std::nullopt;
}

ObjectContextTable ReadObjectContextTable(const Config& c) {
  ObjectContextTable t;
  c.Get("slope", &t.slope);
  c.Get("threshold", &t.threshold);
  HSM_CHECK(std::isfinite(t.slope) && std::isfinite(t.threshold), ConfigError, c.Where("slope"),
            "slope and threshold must be finite numbers");
  const Config classes = c.Child("classes");
  for (const auto& kv : classes.node()) {
    const std::string name = kv.first.as<std::string>();
    const Config e = classes.Child(name);
    ObjectContextTable::Entry entry;
    e.Get("contexts", &entry.contexts);
    e.Get("oriented", &entry.oriented);
    e.Get("detected_as", &entry.detected_as);
    t.classes[name] = std::move(entry);
  }
  std::map<std::string, std::string> seen;
  for (const auto& [name, e] : t.classes) {
    for (const std::string& d : e.detected_as) {
      HSM_CHECK(!t.classes.count(d), ConfigError, classes.Where(name), "detected category '", d,
                "' of '", name, "' is a class of its own");
      const auto [it, fresh] = seen.emplace(d, name);
      HSM_CHECK(fresh, ConfigError, classes.Where(name), "detected category '", d,
                "' is listed under both '", it->second, "' and '", name, "'");
    }
  }
  return t;
}

HumanEvidenceOptions ReadHumanEvidenceOptions(const Config& c) {
  HumanEvidenceOptions o;
  c.Get("nearby_radius_m", &o.nearby_radius_m);  // YAML .inf: everyone in the frame
  c.Get("unknown_blocks", &o.unknown_blocks);
  c.Get("object_support_m", &o.object_support_m);
  const Config p = c.Child("proximity");
  p.Get("sigma_d_m", &o.proximity.sigma_d_m);
  p.Get("sigma_a_rad", &o.proximity.sigma_a_rad);
  const Config l = c.Child("line_cover");
  l.Get("tolerance_m", &o.line_cover.tolerance_m);
  l.Get("exact_max_people", &o.line_cover.exact_max_people);
  l.Get("node_limit", &o.line_cover.node_limit);
  const Config s = c.Child("sources");
  s.Get("mprox", &o.mprox_source);
  s.Get("ord", &o.ord_source);
  s.Get("maxprox", &o.maxprox_source);
  s.Get("object_prefix", &o.object_source_prefix);
  o.Check();
  return o;
}

}  // namespace hsm::perception
