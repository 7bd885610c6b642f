#include "hsm/sim/world.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "hsm/core/config.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/time.h"
#include "hsm/grid/path_planner.h"
#include "hsm/grid/ray.h"
#include "hsm/planning/behaviour_table.h"

namespace hsm::sim {
namespace {

constexpr double kSnapRadiusM = 1.0;  // serve poses snap at most this far (metres)
constexpr const char* kDataPrefix = "$HSM_DATA/";

// "12:34" / "12:34:56" or a number of seconds; ConfigError "<where>..." otherwise.
double ParseTimeText(const std::string& s, const std::string& where) {
  const std::string bad =
      where + "expected a time \"HH:MM\" or seconds since midnight, got '" + s + "'";
  double t = 0;
  if (s.find(':') != std::string::npos) {
    std::vector<int> parts;
    size_t i = 0;
    while (i <= s.size()) {
      size_t j = s.find(':', i);
      if (j == std::string::npos) j = s.size();
      const std::string p = s.substr(i, j - i);
      HSM_CHECK(!p.empty() && p.size() <= 2 &&
                    std::all_of(p.begin(), p.end(), [](char c) { return c >= '0' && c <= '9'; }),
                ConfigError, bad);
      parts.push_back(std::stoi(p));
      i = j + 1;
    }
    HSM_CHECK(parts.size() == 2 || parts.size() == 3, ConfigError, bad);
    HSM_CHECK(parts[1] < 60 && (parts.size() == 2 || parts[2] < 60), ConfigError, bad);
    t = parts[0] * 3600.0 + parts[1] * 60.0 + (parts.size() == 3 ? parts[2] : 0);
  } else {
    char* end = nullptr;
    t = std::strtod(s.c_str(), &end);
    HSM_CHECK(!s.empty() && end == s.c_str() + s.size() && std::isfinite(t), ConfigError, bad);
  }
  HSM_CHECK(t >= 0 && t <= kSecondsPerDay, ConfigError, where, "time ", s,
            " is outside the day [00:00, 24:00]");
  return t;
}

// Reads time `key` of c; required unless `def` is given.
double ReadTime(const Config& c, const std::string& key, std::optional<double> def = {}) {
  std::string s;
  if (!c.Get(key, &s)) {
    HSM_CHECK(def.has_value(), ConfigError, c.Where(key), "missing (a time \"HH:MM\")");
    return *def;
  }
  return ParseTimeText(s, c.Where(key));
}

geometry::Pose2 ReadPose(const Config& c, const std::string& key) {
  std::vector<double> v;
  HSM_CHECK(c.Get(key, &v), ConfigError, c.Where(key), "missing ([x, y, theta])");
  HSM_CHECK(v.size() == 3 && std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]),
            ConfigError, c.Where(key), "needs [x, y, theta] (metres, radians)");
  return geometry::Pose2{v[0], v[1], v[2]};
}

std::string ReadName(const Config& c, const std::string& what) {
  std::string name;
  HSM_CHECK(c.Get("name", &name) && !name.empty(), ConfigError, c.Where("name"), "every ", what,
            " needs a non-empty name");
  return name;
}

std::string PointText(const Eigen::Vector2d& p) {
  return internal::Concat("(", p.x(), ", ", p.y(), ")");
}

// The map path of the world file: `$HSM_DATA/...` expanded, else relative to the world file.
std::string ResolveMapPath(const std::string& map, const std::string& world_path) {
  if (map.rfind(kDataPrefix, 0) == 0) {
    const char* env = std::getenv("HSM_DATA");
    const std::string root = (env && *env) ? env : "../shared/data";
    return JoinPath(root, map.substr(std::string(kDataPrefix).size()));
  }
  if (!map.empty() && map[0] == '/') return map;
  return JoinPath(DirName(world_path), map);
}

// Day-of-week key -> the days it covers (Monday = 0).
std::optional<std::vector<int>> DaysOfKey(const std::string& k) {
  static const char* kNames[7] = {"mon", "tue", "wed", "thu", "fri", "sat", "sun"};
  for (int d = 0; d < 7; ++d)
    if (k == kNames[d]) return std::vector<int>{d};
  if (k == "weekdays") return std::vector<int>{0, 1, 2, 3, 4};
  if (k == "weekend") return std::vector<int>{5, 6};
  if (k == "daily") return std::vector<int>{0, 1, 2, 3, 4, 5, 6};
  return std::nullopt;
}

const char* DayName(int d) {
  static const char* kNames[7] = {"mon", "tue", "wed", "thu", "fri", "sat", "sun"};
  return kNames[d];
}

std::string Clock(double t) {
  const long s = std::lround(t);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld", s / 3600, (s / 60) % 60);
  std::string out = buf;
  if (s % 60 != 0) {
    std::snprintf(buf, sizeof buf, ":%02ld", s % 60);
    out += buf;
  }
  return out;
}

std::vector<std::vector<double>> DiagonalSensing(int k, double d, const std::string& where) {
  HSM_CHECK(std::isfinite(d) && d >= 0 && d <= 1, ConfigError, where,
            "diagonal must be in [0, 1], got ", d);
  HSM_CHECK(k > 1 || d == 1, ConfigError, where, "with one label the diagonal must be 1");
  std::vector<std::vector<double>> m(k, std::vector<double>(k, k > 1 ? (1 - d) / (k - 1) : 0));
  for (int i = 0; i < k; ++i) m[i][i] = d;
  return m;
}

void ReadSensing(const Config& robot, int k, RobotSpec* spec) {
  const YAML::Node& n = robot.node();
  if (!n.IsMap() || !n["sensing"]) {
    spec->sensing = DiagonalSensing(k, 0.8, robot.Where("sensing"));
    return;
  }
  if (n["sensing"].IsScalar()) {
    double d = 0;
    robot.Get("sensing", &d);
    spec->sensing = DiagonalSensing(k, d, robot.Where("sensing"));
    return;
  }
  const Config s = robot.Child("sensing");
  double d = 0;
  std::vector<std::vector<double>> m;
  const bool has_d = s.Get("diagonal", &d), has_m = s.Get("matrix", &m);
  HSM_CHECK(has_d != has_m, ConfigError, robot.Where("sensing"),
            "give exactly one of diagonal or matrix");
  if (has_d) {
    spec->sensing = DiagonalSensing(k, d, s.Where("diagonal"));
    return;
  }
  HSM_CHECK(static_cast<int>(m.size()) == k, ConfigError, s.Where("matrix"), "needs ", k,
            " rows (one per label), got ", m.size());
  for (int i = 0; i < k; ++i) {
    HSM_CHECK(static_cast<int>(m[i].size()) == k, ConfigError, s.Where("matrix"), "row ", i,
              " needs ", k, " entries, got ", m[i].size());
    double sum = 0;
    for (double v : m[i]) {
      HSM_CHECK(std::isfinite(v) && v >= 0, ConfigError, s.Where("matrix"), "row ", i,
                " has a negative or non-finite entry ", v);
      sum += v;
    }
    HSM_CHECK(std::abs(sum - 1) <= 1e-6, ConfigError, s.Where("matrix"), "row ", i, " sums to ",
              sum, ", not 1");
  }
  spec->sensing = std::move(m);
}

Distribution ReadContexts(const Config& block, const LabelSet& labels) {
  HSM_CHECK(block.Has("contexts"), ConfigError, block.Where("contexts"),
            "missing ({context: probability, ...})");
  const Config c = block.Child("contexts");
  Distribution p(labels.size(), 0.0);
  double sum = 0;
  for (const auto& kv : c.node()) {
    const std::string name = kv.first.as<std::string>();
    const std::optional<int> e = labels.Find(name);
    HSM_CHECK(e.has_value(), ConfigError, c.Where(name), "unknown context '", name,
              "' (not in the label set)");
    double v = 0;
    c.Get(name, &v);
    HSM_CHECK(std::isfinite(v) && v >= 0, ConfigError, c.Where(name),
              "probability must be >= 0, got ", v);
    p[*e] = v;
    sum += v;
  }
  HSM_CHECK(std::abs(sum - 1) <= 1e-6, ConfigError, block.Where("contexts"),
            "probabilities sum to ", sum, ", not 1");
  return p;
}

// SplitMix64 finaliser.
uint64_t Mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double Gauss(Rng& rng) {
  const double u1 = std::max(rng.Uniform01(), 1e-300), u2 = rng.Uniform01();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

}  // namespace

std::optional<int> World::FindPsl(const std::string& name) const {
  for (size_t i = 0; i < psls.size(); ++i)
    if (psls[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> World::FindPerson(const std::string& name) const {
  for (size_t i = 0; i < people.size(); ++i)
    if (people[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> World::FindServicePoint(const std::string& name) const {
  for (size_t i = 0; i < service_points.size(); ++i)
    if (service_points[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

World LoadWorld(const std::string& yaml_path) {
  HSM_CHECK(FileExists(yaml_path), IoError, yaml_path, ": world file not found");
  const Config c = Config::LoadFile(yaml_path);
  World w;
  w.path = yaml_path;

  // Labels.
  std::vector<std::string> label_names;
  if (c.Get("labels", &label_names)) {
    HSM_CHECK(!label_names.empty(), ConfigError, c.Where("labels"), "must not be empty");
    try {
      w.labels = LabelSet(label_names);
    } catch (const ConfigError& e) {
      throw ConfigError(c.Where("labels") + e.what());
    }
  } else {
    w.labels = LabelSet::OfficeContexts();
  }
  const int k = w.labels.size();

  // Map.
  std::string map;
  HSM_CHECK(c.Get("map", &map) && !map.empty(), ConfigError, c.Where("map"),
            "missing (a map_server YAML, relative to the world file or $HSM_DATA/...)");
  w.map_yaml = ResolveMapPath(map, yaml_path);
  HSM_CHECK(FileExists(w.map_yaml), IoError, c.Where("map"), "map file ", w.map_yaml, " not found",
            map.rfind(kDataPrefix, 0) == 0 ? " (set HSM_DATA)" : "");
  w.map = grid::LoadOccupancyGrid(w.map_yaml);

  // Day and step.
  if (c.Has("day")) {
    const Config day = c.Child("day");
    w.day_start_s = ReadTime(day, "start", 0.0);
    w.day_end_s = ReadTime(day, "end", kSecondsPerDay);
    HSM_CHECK(w.day_end_s > w.day_start_s, ConfigError, c.Where("day"), "end ", Clock(w.day_end_s),
              " must be after start ", Clock(w.day_start_s));
  }
  c.Get("step_s", &w.step_s);
  HSM_CHECK(std::isfinite(w.step_s) && w.step_s > 0, ConfigError, c.Where("step_s"),
            "must be > 0, got ", w.step_s);
  c.Get("call_rate_per_hour", &w.call_rate_per_hour);
  HSM_CHECK(std::isfinite(w.call_rate_per_hour) && w.call_rate_per_hour >= 0, ConfigError,
            c.Where("call_rate_per_hour"), "must be >= 0, got ", w.call_rate_per_hour);

  // Robot (first: the planner's inflation needs its radius).
  HSM_CHECK(c.Has("robot"), ConfigError, c.Where("robot"), "missing");
  const Config rc = c.Child("robot");
  RobotSpec& r = w.robot;
  r.start = ReadPose(rc, "start");
  rc.Get("speed_m_s", &r.speed_m_s);
  rc.Get("radius_m", &r.radius_m);
  rc.Get("fov_rad", &r.fov_rad);
  rc.Get("range_m", &r.range_m);
  rc.Get("sense_interval_s", &r.sense_interval_s);
  HSM_CHECK(std::isfinite(r.speed_m_s) && r.speed_m_s > 0, ConfigError, rc.Where("speed_m_s"),
            "must be > 0, got ", r.speed_m_s);
  HSM_CHECK(std::isfinite(r.radius_m) && r.radius_m >= 0, ConfigError, rc.Where("radius_m"),
            "must be >= 0, got ", r.radius_m);
  HSM_CHECK(std::isfinite(r.fov_rad) && r.fov_rad > 0 && r.fov_rad <= 2 * M_PI, ConfigError,
            rc.Where("fov_rad"), "must be in (0, 2 pi], got ", r.fov_rad);
  HSM_CHECK(std::isfinite(r.range_m) && r.range_m > 0, ConfigError, rc.Where("range_m"),
            "must be > 0, got ", r.range_m);
  HSM_CHECK(std::isfinite(r.sense_interval_s) && r.sense_interval_s >= 0, ConfigError,
            rc.Where("sense_interval_s"), "must be >= 0, got ", r.sense_interval_s);
  ReadSensing(rc, k, &r);

  grid::PathOptions po;
  po.robot_radius_m = r.radius_m;
  const grid::PathPlanner planner(w.map, po);
  const Eigen::Vector2d start = r.start.position();
  HSM_CHECK(planner.Traversable(start), ConfigError, rc.Where("start"), PointText(start),
            " is not traversable for a robot of radius ", r.radius_m, " m on ", w.map_yaml,
            " (in a wall, unknown space or too close to an obstacle)");

  std::set<std::string> place_names;
  // PSLs.
  for (const Config& pc : c.List("psls")) {
    Psl p;
    p.name = ReadName(pc, "PSL");
    HSM_CHECK(place_names.insert(p.name).second, ConfigError, pc.Where("name"), "duplicate name '",
              p.name, "'");
    const std::string what = internal::Concat(pc.Where("pose"), "PSL '", p.name, "' at ");
    p.pose = ReadPose(pc, "pose");
    std::vector<std::string> sides;
    if (pc.Get("sides", &sides)) {
      HSM_CHECK(!sides.empty(), ConfigError, pc.Where("sides"),
                "needs at least one of left, right (the robot never serves from behind)");
      for (const auto& s : sides) {
        HSM_CHECK(s == "left" || s == "right", ConfigError, pc.Where("sides"),
                  "sides are left or right, got '", s, "'");
        const ServeSide side = s == "left" ? ServeSide::kLeft : ServeSide::kRight;
        HSM_CHECK(std::find(p.sides.begin(), p.sides.end(), side) == p.sides.end(), ConfigError,
                  pc.Where("sides"), "side '", s, "' given twice");
        p.sides.push_back(side);
      }
    } else {
      p.sides = {ServeSide::kLeft, ServeSide::kRight};
    }
    pc.Get("serve_distance_m", &p.serve_distance_m);
    HSM_CHECK(std::isfinite(p.serve_distance_m) && p.serve_distance_m > 0, ConfigError,
              pc.Where("serve_distance_m"), "must be > 0, got ", p.serve_distance_m);
    const Eigen::Vector2d person = p.pose.position();
    const std::optional<Eigen::Vector2i> cell = w.map.WorldToCell(person.x(), person.y());
    HSM_CHECK(cell.has_value(), ConfigError, what, PointText(person), " is outside the map");
    HSM_CHECK(w.map.IsFree((*cell)(0), (*cell)(1)), ConfigError, what, PointText(person),
              " is inside a wall (an occupied or unknown cell of ", w.map_yaml, ")");
    for (ServeSide side : p.sides) {
      const double a = p.pose.theta + (side == ServeSide::kLeft ? M_PI / 2 : -M_PI / 2);
      const Eigen::Vector2d ideal =
          person + p.serve_distance_m * Eigen::Vector2d(std::cos(a), std::sin(a));
      const char* side_name = side == ServeSide::kLeft ? "left" : "right";
      const std::optional<Eigen::Vector2d> snap = planner.NearestFree(ideal, kSnapRadiusM, start);
      HSM_CHECK(snap.has_value(), ConfigError, what, PointText(person), ": no serve pose on the ",
                side_name, " side: no cell within ", kSnapRadiusM, " m of ", PointText(ideal),
                " is traversable and reachable from the robot start (radius ", r.radius_m,
                " m); the PSL is unreachable from that side");
      HSM_CHECK(grid::LineOfSight(w.map, *snap, person, true), ConfigError, what, PointText(person),
                ": unreachable from the ", side_name, " side: the nearest reachable cell ",
                PointText(*snap), " has no line of sight to the person (a wall between them)");
      HSM_CHECK((*snap - person).norm() >= 0.5 * p.serve_distance_m, ConfigError, what,
                PointText(person), ": the ", side_name, " serve pose ", PointText(*snap),
                " is too close to the person (", (*snap - person).norm(), " m < half of ",
                "serve_distance_m); there is no room on that side");
      const Eigen::Vector2d d = person - *snap;
      p.serve_poses.push_back(geometry::Pose2{snap->x(), snap->y(), std::atan2(d.y(), d.x())});
    }
    w.psls.push_back(std::move(p));
  }
  HSM_CHECK(!w.psls.empty(), ConfigError, c.Where("psls"), "needs at least one PSL");

  // Service points.
  for (const Config& sc : c.List("service_points")) {
    ServicePoint s;
    s.name = ReadName(sc, "service point");
    HSM_CHECK(place_names.insert(s.name).second, ConfigError, sc.Where("name"), "duplicate name '",
              s.name, "' (PSL and service point names share one namespace)");
    s.pose = ReadPose(sc, "pose");
    sc.Get("items", &s.items);
    const Eigen::Vector2d q = s.pose.position();
    HSM_CHECK(planner.Traversable(q), ConfigError, sc.Where("pose"), "service point '", s.name,
              "' at ", PointText(q), " is not traversable for a robot of radius ", r.radius_m,
              " m (inside a wall or too close to one)");
    HSM_CHECK(planner.Reachable(start, q), ConfigError, sc.Where("pose"), "service point '", s.name,
              "' at ", PointText(q), " is unreachable from the robot start");
    w.service_points.push_back(std::move(s));
  }

  // People.
  for (const Config& pc : c.List("people")) {
    Person p;
    p.name = ReadName(pc, "person");
    HSM_CHECK(!w.FindPerson(p.name), ConfigError, pc.Where("name"), "duplicate person '", p.name,
              "'");
    double jitter_min = 0;
    pc.Get("jitter_min", &jitter_min);
    HSM_CHECK(std::isfinite(jitter_min) && jitter_min >= 0, ConfigError, pc.Where("jitter_min"),
              "must be >= 0, got ", jitter_min);
    p.jitter_s = jitter_min * kSecondsPerMinute;
    pc.Get("absent_day_probability", &p.absent_day_probability);
    HSM_CHECK(std::isfinite(p.absent_day_probability) && p.absent_day_probability >= 0 &&
                  p.absent_day_probability <= 1,
              ConfigError, pc.Where("absent_day_probability"), "must be in [0, 1], got ",
              p.absent_day_probability);
    const Config wc = pc.Child("weekly");
    for (const auto& kv : wc.node()) {
      const std::string key = kv.first.as<std::string>();
      const std::optional<std::vector<int>> days = DaysOfKey(key);
      HSM_CHECK(days.has_value(), ConfigError, wc.Where(key), "unknown day '", key,
                "' (mon, tue, wed, thu, fri, sat, sun, weekdays, weekend, daily)");
      for (const Config& bc : wc.List(key)) {
        ScheduleBlock b;
        b.from_s = ReadTime(bc, "from");
        b.to_s = ReadTime(bc, "to");
        HSM_CHECK(b.to_s > b.from_s, ConfigError, bc.Where("to"), Clock(b.to_s),
                  " must be after from ", Clock(b.from_s));
        std::string psl;
        HSM_CHECK(bc.Get("psl", &psl), ConfigError, bc.Where("psl"), "missing");
        const std::optional<int> pi = w.FindPsl(psl);
        HSM_CHECK(pi.has_value(), ConfigError, bc.Where("psl"), "unknown PSL '", psl, "'");
        b.psl = *pi;
        b.contexts = ReadContexts(bc, w.labels);
        for (int d : *days) p.week[d].push_back(b);
      }
    }
    for (int d = 0; d < 7; ++d) {
      auto& blocks = p.week[d];
      std::stable_sort(
          blocks.begin(), blocks.end(),
          [](const ScheduleBlock& a, const ScheduleBlock& b) { return a.from_s < b.from_s; });
      for (size_t i = 1; i < blocks.size(); ++i)
        HSM_CHECK(blocks[i].from_s >= blocks[i - 1].to_s, ConfigError, pc.Where("weekly"),
                  "person '", p.name, "' has overlapping blocks on ", DayName(d), ": ",
                  Clock(blocks[i - 1].from_s), "-", Clock(blocks[i - 1].to_s), " at ",
                  w.psls[blocks[i - 1].psl].name, " and ", Clock(blocks[i].from_s), "-",
                  Clock(blocks[i].to_s), " at ", w.psls[blocks[i].psl].name);
    }
    w.people.push_back(std::move(p));
  }

  // Calls.
  const planning::BehaviourTable tasks = planning::BehaviourTable::Thesis();
  for (const Config& cc : c.List("calls")) {
    Call call;
    HSM_CHECK(cc.Get("day", &call.day), ConfigError, cc.Where("day"), "missing (0-based day)");
    HSM_CHECK(call.day >= 0, ConfigError, cc.Where("day"), "must be >= 0, got ", call.day);
    call.time_s = ReadTime(cc, "time");
    std::string caller, to;
    HSM_CHECK(cc.Get("caller", &caller), ConfigError, cc.Where("caller"), "missing");
    const std::optional<int> ci = w.FindPerson(caller);
    HSM_CHECK(ci.has_value(), ConfigError, cc.Where("caller"), "unknown person '", caller, "'");
    call.caller = *ci;
    HSM_CHECK(cc.Get("task", &call.task), ConfigError, cc.Where("task"), "missing");
    if (!tasks.tasks.count(call.task)) {
      std::string known;
      for (const auto& [name, spec] : tasks.tasks) known += (known.empty() ? "" : ", ") + name;
      throw ConfigError(cc.Where("task") + "unknown task '" + call.task + "' (known: " + known +
                        ")");
    }
    if (cc.Get("to", &to)) {
      const std::optional<int> ti = w.FindPerson(to);
      HSM_CHECK(ti.has_value(), ConfigError, cc.Where("to"), "unknown person '", to, "'");
      call.to = *ti;
    }
    cc.Get("priority", &call.priority);
    planning::ParsePriority(call.priority, cc.Where("priority"));
    w.calls.push_back(std::move(call));
  }
  std::stable_sort(w.calls.begin(), w.calls.end(), [](const Call& a, const Call& b) {
    return a.day != b.day ? a.day < b.day : a.time_s < b.time_s;
  });

  c.Finish();
  return w;
}

std::optional<Segment> PersonDay::At(double t_s) const {
  auto it = std::upper_bound(segments.begin(), segments.end(), t_s,
                             [](double t, const Segment& s) { return t < s.from_s; });
  if (it == segments.begin()) return std::nullopt;
  --it;
  if (t_s < it->to_s) return *it;
  return std::nullopt;
}

std::vector<PersonDay> SampleDay(const World& w, int day, uint64_t seed) {
  HSM_CHECK(day >= 0, DataError, "SampleDay: day must be >= 0, got ", day);
  std::vector<PersonDay> out(w.people.size());
  const int dow = day % 7;
  for (size_t pi = 0; pi < w.people.size(); ++pi) {
    const Person& person = w.people[pi];
    // One stream per (seed, day, person): a day does not depend on the other days or people.
    Rng rng(Mix(Mix(seed * 1000003ull + static_cast<uint64_t>(day)) ^
                Mix(0x5EEDull + static_cast<uint64_t>(pi))));
    PersonDay& pd = out[pi];
    pd.absent = rng.Uniform01() < person.absent_day_probability;
    if (pd.absent) continue;
    const auto& blocks = person.week[dow];
    // The distinct block edges, each jittered once (a shared edge of two touching blocks moves
    // both), then clipped to 45 % of the gap to each neighbouring edge and to [0, 24 h], so the
    // edges keep their order and every block and gap keeps >= 10 % of its length.
    std::vector<double> edges;
    for (const auto& b : blocks) {
      edges.push_back(b.from_s);
      edges.push_back(b.to_s);
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<double> moved(edges.size());
    for (size_t i = 0; i < edges.size(); ++i) {
      const double lo = i > 0 ? edges[i] - 0.45 * (edges[i] - edges[i - 1]) : 0.0;
      const double hi =
          i + 1 < edges.size() ? edges[i] + 0.45 * (edges[i + 1] - edges[i]) : kSecondsPerDay;
      const double j = edges[i] + person.jitter_s * Gauss(rng);
      moved[i] = std::clamp(j, std::min(lo, edges[i]), std::max(hi, edges[i]));
    }
    auto edge = [&](double t) {
      return moved[std::lower_bound(edges.begin(), edges.end(), t) - edges.begin()];
    };
    for (const auto& b : blocks) {
      Segment s;
      s.from_s = edge(b.from_s);
      s.to_s = edge(b.to_s);
      s.psl = b.psl;
      s.context = rng.SampleIndex(b.contexts);
      pd.segments.push_back(s);
    }
  }
  return out;
}

}  // namespace hsm::sim
