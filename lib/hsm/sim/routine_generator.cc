#include "hsm/sim/routine_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/labels.h"
#include "hsm/core/time.h"
#include "hsm/grid/ray.h"
#include "hsm/io/observation_log.h"

namespace hsm::sim {
namespace {

constexpr double kRes = 0.05;  // metres per occupancy cell
constexpr double kWidthM = 24.0, kHeightM = 14.0;

// Context ids in the timelines: 0 = None, then the office contexts in LabelSet order.
enum Ctx { kNone = 0, kConcentrating, kTired, kRelaxed, kNapping, kSocial, kNeutral };

class Painter {
 public:
  Painter()
      : w_(static_cast<int>(kWidthM / kRes)),
        h_(static_cast<int>(kHeightM / kRes)),
        cells_(static_cast<size_t>(w_) * h_, grid::OccupancyGrid::kFree) {}
  // Fills the axis-aligned rectangle [x0, x1] x [y0, y1] (metres) with `v`.
  void Rect(double x0, double y0, double x1, double y1, int8_t v = grid::OccupancyGrid::kOccupied) {
    const int ix0 = std::max(0, static_cast<int>(std::floor(x0 / kRes)));
    const int ix1 = std::min(w_ - 1, static_cast<int>(std::ceil(x1 / kRes)) - 1);
    const int iy0 = std::max(0, static_cast<int>(std::floor(y0 / kRes)));
    const int iy1 = std::min(h_ - 1, static_cast<int>(std::ceil(y1 / kRes)) - 1);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) cells_[static_cast<size_t>(iy) * w_ + ix] = v;
  }
  // A horizontal wall at y from x0 to x1 with door gaps [a, b].
  void HWall(double y, double x0, double x1, const std::vector<std::pair<double, double>>& doors) {
    double x = x0;
    for (const auto& [a, b] : doors) {
      Rect(x, y - 0.075, a, y + 0.075);
      x = b;
    }
    Rect(x, y - 0.075, x1, y + 0.075);
  }
  grid::OccupancyGrid Grid() const {
    return grid::OccupancyGrid(w_, h_, kRes, geometry::Pose2{0, 0, 0}, cells_);
  }

 private:
  int w_, h_;
  std::vector<int8_t> cells_;
};

// "p3" style names (snprintf: GCC 12 warns falsely about Numbered("p", i), -Wrestrict).
std::string Numbered(const char* prefix, int i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%d", prefix, i);
  return buf;
}

// Standard normal from two uniforms (Box-Muller), deterministic across platforms.
double Gauss(Rng& rng) {
  const double u1 = std::max(rng.Uniform01(), 1e-300), u2 = rng.Uniform01();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

}  // namespace

void OfficeRoutineOptions::Check() const {
  HSM_CHECK(people >= 1 && people <= 8, ConfigError, "people must be in 1..8, got ", people);
  HSM_CHECK(days >= 1 && days <= 3660, ConfigError, "days must be in 1..3660, got ", days);
  HSM_CHECK(jitter_min >= 0 && jitter_min <= 120, ConfigError, "jitter_min must be in [0, 120]");
  HSM_CHECK(absent_day_probability >= 0 && absent_day_probability <= 1, ConfigError,
            "absent_day_probability must be in [0, 1]");
  HSM_CHECK(classifier_diagonal > 0 && classifier_diagonal <= 1, ConfigError,
            "classifier_diagonal must be in (0, 1]");
  HSM_CHECK(robot_fov_rad > 0 && robot_range_m > 0 && robot_dwell_min >= 1, ConfigError,
            "robot fov, range and dwell must be positive");
  for (size_t i = 0; i < rhythms.size(); ++i) {
    const PlantedRhythm& r = rhythms[i];
    HSM_CHECK(std::isfinite(r.period_h) && r.period_h >= 2.0 / 60 && r.period_h <= 24 * 3660,
              ConfigError, "rhythms[", i, "].period_h must be in [2 min, 10 years], got ",
              r.period_h);
    HSM_CHECK(r.duty > 0 && r.duty < 1, ConfigError, "rhythms[", i, "].duty must be in (0, 1)");
    HSM_CHECK(std::isfinite(r.phase_h), ConfigError, "rhythms[", i, "].phase_h is not finite");
    HSM_CHECK(LabelSet::OfficeContexts().Find(r.context), ConfigError, "rhythms[", i,
              "].context: '", r.context, "' is not an office context");
    HSM_CHECK(r.otherwise.empty() || LabelSet::OfficeContexts().Find(r.otherwise), ConfigError,
              "rhythms[", i, "].otherwise: '", r.otherwise, "' is not an office context");
  }
}

void ReadOfficeRoutineOptions(const Config& c, OfficeRoutineOptions* o) {
  c.Get("people", &o->people);
  c.Get("days", &o->days);
  c.Get("jitter_min", &o->jitter_min);
  c.Get("absent_day_probability", &o->absent_day_probability);
  c.Get("classifier_diagonal", &o->classifier_diagonal);
  c.Get("robot_fov_rad", &o->robot_fov_rad);
  c.Get("robot_range_m", &o->robot_range_m);
  c.Get("robot_dwell_min", &o->robot_dwell_min);
  if (c.Has("rhythms")) {
    o->rhythms.clear();
    for (const Config& r : c.List("rhythms")) {
      PlantedRhythm pr;
      r.Get("period_h", &pr.period_h);
      r.Get("duty", &pr.duty);
      r.Get("phase_h", &pr.phase_h);
      r.Get("place", &pr.place);
      r.Get("context", &pr.context);
      r.Get("otherwise", &pr.otherwise);
      o->rhythms.push_back(pr);
    }
  }
}

OfficeWorld DrawOffice(int people) {
  Painter p;
  // Outer walls.
  p.Rect(0, 0, kWidthM, 0.15);
  p.Rect(0, kHeightM - 0.15, kWidthM, kHeightM);
  p.Rect(0, 0, 0.15, kHeightM);
  p.Rect(kWidthM - 0.15, 0, kWidthM, kHeightM);
  // Corridor y in [6, 8]; doors of the four offices (top) and the three rooms below.
  p.HWall(8.0, 0, kWidthM, {{2.4, 3.6}, {8.4, 9.6}, {14.4, 15.6}, {20.4, 21.6}});
  p.HWall(6.0, 0, kWidthM, {{3.2, 4.8}, {11.2, 12.8}, {19.2, 20.8}});
  for (double x : {6.0, 12.0, 18.0}) p.Rect(x - 0.075, 8.0, x + 0.075, kHeightM);
  for (double x : {8.0, 16.0}) p.Rect(x - 0.075, 0, x + 0.075, 6.0);
  // Furniture: desks in the offices and the open area, meeting table, kitchen counter.
  OfficeWorld w;
  for (int i = 0; i < people; ++i) {
    if (i < 4) {
      const double x = 3.0 + 6.0 * i;
      p.Rect(x - 0.6, 12.2, x + 0.6, 12.8);
      w.places.push_back({Numbered("desk_", i), geometry::Pose2{x, 11.6, M_PI / 2}, {}});
    } else {
      const double x = 17.5 + 2.0 * (i - 4);
      p.Rect(x - 0.6, 1.0, x + 0.6, 1.6);
      w.places.push_back({Numbered("desk_", i), geometry::Pose2{x, 2.2, -M_PI / 2}, {}});
    }
  }
  p.Rect(2.0, 2.4, 6.0, 3.6);    // meeting table
  p.Rect(9.0, 0.15, 15.0, 0.8);  // kitchen counter
  w.places.push_back({"meeting_room", geometry::Pose2{4.0, 4.2, -M_PI / 2}, {}});
  w.places.push_back({"kitchen", geometry::Pose2{12.0, 2.0, -M_PI / 2}, {}});
  w.places.push_back({"sofa", geometry::Pose2{14.5, 4.5, M_PI}, {}});
  w.map = p.Grid();
  // Patrol: into every office, the meeting room, the kitchen and the open area.
  for (int i = 0; i < std::min(people, 4); ++i)
    w.waypoints.push_back({3.0 + 6.0 * i, 8.8, M_PI / 2});
  w.waypoints.push_back({4.0, 5.6, -M_PI / 2});
  w.waypoints.push_back({11.0, 5.5, -0.9});
  if (people > 4) w.waypoints.push_back({20.0, 5.4, -M_PI / 2});
  return w;
}

std::vector<io::Timeline> GenerateRoutines(const OfficeRoutineOptions& o, const OfficeWorld& w) {
  o.Check();
  const int n_places = static_cast<int>(w.places.size());
  const int meeting = n_places - 3, kitchen = n_places - 2, sofa = n_places - 1;
  const int outside = n_places;
  std::vector<std::string> act = {"None"};
  const LabelSet contexts = LabelSet::OfficeContexts();
  for (const auto& n : contexts.names()) act.push_back(n);
  std::vector<std::string> loc;
  for (const auto& p : w.places) loc.push_back(p.name);
  loc.push_back("outside");
  Rng rng(o.seed);
  std::vector<io::Timeline> out;
  for (int person = 0; person < o.people; ++person) {
    io::Timeline tl;
    tl.dir = Numbered("p", person);
    tl.activity_names = act;
    tl.location_names = loc;
    tl.none_activity = 0;
    tl.activity.assign(static_cast<size_t>(o.days) * io::Timeline::kMinutesPerDay, kNone);
    tl.location.assign(tl.activity.size(), outside);
    const int desk = person;
    for (int day = 0; day < o.days; ++day) {
      const int dow = day % 7;  // 0 = Monday
      const size_t base = static_cast<size_t>(day) * io::Timeline::kMinutesPerDay;
      auto at = [&](double hours) {  // minute of the day, with jitter
        return std::clamp(static_cast<int>(std::lround(hours * 60 + o.jitter_min * Gauss(rng))), 0,
                          io::Timeline::kMinutesPerDay);
      };
      auto paint = [&](int from, int to, int place, int ctx) {
        for (int m = std::max(0, from); m < std::min(to, io::Timeline::kMinutesPerDay); ++m) {
          tl.activity[base + m] = ctx;
          tl.location[base + m] = place;
        }
      };
      const bool absent = rng.Uniform01() < o.absent_day_probability;
      if (dow >= 5) {
        // Weekends: only the first person comes in, on Saturday mornings.
        if (person == 0 && dow == 5 && !absent) paint(at(10.0), at(13.0), desk, kConcentrating);
        continue;
      }
      if (absent) continue;
      const int arrive = at(8.5 + person / 6.0), leave = at(dow == 4 ? 16.0 : 17.5);
      paint(arrive, leave, desk, kConcentrating);
      paint(arrive, arrive + 10, desk, kNeutral);  // settling in
      // Morning coffee: social when the person is a talker (even ids), relaxed otherwise.
      const int coffee = at(10.0);
      paint(coffee, coffee + 20, kitchen, person % 2 == 0 ? kSocial : kRelaxed);
      const int lunch = at(12.0);
      paint(lunch, lunch + 45, kitchen, kSocial);
      // After lunch: person 1 naps on the sofa, the others are tired at their desks.
      if (person == 1)
        paint(lunch + 45, lunch + 75, sofa, kNapping);
      else
        paint(lunch + 45, lunch + 70, desk, kTired);
      if (dow == 0 || dow == 2) paint(at(14.0), at(14.5), meeting, kSocial);         // stand-up
      if (dow == 1 || dow == 3) paint(at(14.0), at(15.0), meeting, kConcentrating);  // project
      const int brk = at(15.5);
      paint(brk, brk + 15, person % 2 == 1 ? sofa : kitchen, kRelaxed);
      paint(std::max(brk + 15, leave - 45), leave, desk, kTired);
      // Outside office hours nobody is in: painting above never reaches before arrival/after
      // leaving except by jitter; clear those minutes.
      for (int m = 0; m < io::Timeline::kMinutesPerDay; ++m)
        if (m < arrive || m >= leave) {
          tl.activity[base + m] = kNone;
          tl.location[base + m] = outside;
        }
    }
    out.push_back(std::move(tl));
  }
  for (size_t i = 0; i < o.rhythms.size(); ++i) {
    const PlantedRhythm& r = o.rhythms[i];
    int place = -1;
    for (int p = 0; p < n_places; ++p)
      if (w.places[p].name == r.place) place = p;
    HSM_CHECK(place >= 0, ConfigError, "rhythms[", i, "].place: the office has no place '", r.place,
              "'");
    io::Timeline tl;
    tl.dir = Numbered("r", static_cast<int>(i));
    tl.activity_names = act;
    tl.location_names = loc;
    tl.none_activity = 0;
    tl.activity.assign(static_cast<size_t>(o.days) * io::Timeline::kMinutesPerDay, kNone);
    tl.location.assign(tl.activity.size(), outside);
    const int ctx = 1 + *contexts.Find(r.context);
    const int other = r.otherwise.empty() ? kNone : 1 + *contexts.Find(r.otherwise);
    for (size_t m = 0; m < tl.activity.size(); ++m) {
      const double cycle = (static_cast<double>(m) / 60 - r.phase_h) / r.period_h;
      tl.activity[m] = cycle - std::floor(cycle) < r.duty ? ctx : other;
      if (tl.activity[m] != kNone) tl.location[m] = place;
    }
    out.push_back(std::move(tl));
  }
  return out;
}

long long WriteOfficeDataset(const OfficeRoutineOptions& o, const std::string& dir) {
  o.Check();
  const OfficeWorld w = DrawOffice(o.people);
  const std::vector<io::Timeline> people = GenerateRoutines(o, w);
  MakeDirs(dir);
  grid::SaveOccupancyGrid(w.map, JoinPath(dir, "office.yaml"));
  std::string places = "# Places of the generated office (hsm generate office).\nplaces:\n";
  for (const auto& p : w.places) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "  - {name: %s, pose: [%.3f, %.3f, %.4f]}\n", p.name.c_str(),
                  p.pose->x, p.pose->y, p.pose->theta);
    places += buf;
  }
  AtomicWriteFile(JoinPath(dir, "places.yaml"), places);
  // The patrol log: the robot dwells at each waypoint; people it sees get a posture-classifier
  // likelihood (a detection j drawn from the confusion row of their true context, then the
  // column C[.][j]) and their true context.
  const LabelSet labels = LabelSet::OfficeContexts();
  const int k = labels.size();
  const double d = o.classifier_diagonal, off = (1 - d) / (k - 1);
  // Each timeline carries that classifier as its confusion.matrix (row 0: None, as ECAI data
  // sets have it), so `hsm eval timeline --classifiers matrix` runs on generated offices.
  std::string matrix;
  for (int i = 0; i <= k; ++i) {
    for (int j = 0; j <= k; ++j) {
      const double v = i == 0 || j == 0 ? (i == j ? 1.0 : 0.0) : (i == j ? d : off);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.9g", j ? " " : "", v);
      matrix += buf;
    }
    matrix += '\n';
  }
  for (const auto& tl : people) {
    const std::string tdir = JoinPath(dir, "timelines/" + tl.dir);
    io::WriteTimeline(tl, tdir);
    AtomicWriteFile(JoinPath(tdir, "confusion.matrix"), matrix);
  }
  Rng rng(o.seed ^ 0x9e3779b97f4a7c15ULL);
  io::ObservationLogWriter log(JoinPath(dir, "observations.jsonl"), labels);
  const int n_places = static_cast<int>(w.places.size());
  long long records = 0;
  const long long minutes = static_cast<long long>(o.days) * io::Timeline::kMinutesPerDay;
  for (long long m = 0; m < minutes; ++m) {
    const auto& wp = w.waypoints[(m / o.robot_dwell_min) % w.waypoints.size()];
    io::Observation rec;
    rec.t = m * kSecondsPerMinute;
    rec.robot = "r1";
    rec.pose = wp;
    rec.fov_rad = o.robot_fov_rad;
    rec.range_m = o.robot_range_m;
    for (int i = 0; i < static_cast<int>(people.size()); ++i) {
      const int ctx = people[i].activity[m];
      const int place = people[i].location[m];
      if (ctx == kNone || place >= n_places) continue;
      // Seats around shared places, so people in one room stand apart.
      const auto& pose = *w.places[place].pose;
      // Planted rhythms' people sit at the place itself.
      const bool shared = place >= n_places - 3 && i < o.people;
      const double dx = shared ? 0.7 * (i % 4) - 1.05 : 0.0;
      const Eigen::Vector2d at(pose.x + dx, pose.y);
      const Eigen::Vector2d rel = at - wp.position();
      if (rel.norm() > o.robot_range_m ||
          std::abs(geometry::WrapToPi(std::atan2(rel.y(), rel.x()) - wp.theta)) >
              o.robot_fov_rad / 2 ||
          !grid::LineOfSight(w.map, wp.position(), at))
        continue;
      const int truth = ctx - 1;
      std::vector<double> row(k, off);
      row[truth] = d;
      const int j = rng.SampleIndex(row);
      Distribution lik(k, off);  // column j of the confusion matrix, normalised
      lik[j] = d;
      Normalize(lik);
      io::PersonObservation po;
      po.id = people[i].dir;
      po.x = at.x();
      po.y = at.y();
      po.theta = pose.theta;
      po.evidence.push_back({"S", lik, std::nullopt});
      po.truth = labels.name(truth);
      rec.people.push_back(std::move(po));
    }
    log.Write(rec);
    ++records;
  }
  log.Close();
  return records;
}

}  // namespace hsm::sim
