#include "hsm/perception/group_detection.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <set>
#include <unordered_map>

#include "hsm/core/error.h"
#include "hsm/geometry/pose.h"

namespace hsm::perception {
namespace {

using geometry::Pose2;

// Sorted members, groups sorted by first member.
Groups Canonical(Groups g) {
  for (auto& m : g) std::sort(m.begin(), m.end());
  std::sort(g.begin(), g.end());
  return g;
}

// ---- Proximity baseline ------------------------------------------------------------------------

Groups DetectByProximity(std::span<const io::GroupPerson> people, const GroupDetectionOptions& o) {
  const int n = static_cast<int>(people.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (int i = 0; i < n; ++i) {
    const Pose2 pi{people[i].x_m, people[i].y_m, people[i].theta_rad};
    for (int j = i + 1; j < n; ++j) {
      const Pose2 pj{people[j].x_m, people[j].y_m, people[j].theta_rad};
      if (geometry::Proximity(pi, pj, o.proximity) >= o.proximity_threshold)
        parent[find(i)] = find(j);
    }
  }
  std::map<int, std::vector<int>> components;
  for (int i = 0; i < n; ++i) components[find(i)].push_back(people[i].id);
  Groups out;
  for (auto& [root, ids] : components)
    if (ids.size() >= 2) out.push_back(std::move(ids));
  return Canonical(std::move(out));
}

// ---- O-space voting ----------------------------------------------------------------------------

// Member sets of the o-space solver (member indices into the frame's people). Sorted vectors
// serve any frame; frames of up to 64 people use bit masks, which need no allocation. Both visit
// members in increasing index order, so sums and results are the same.
struct VectorSets {
  using Set = std::vector<int>;
  static Set One(int i) { return {i}; }
  static Set Union(const Set& a, const Set& b) {
    Set u;
    u.reserve(a.size() + b.size());
    std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(u));
    return u;
  }
  static Set Without(const Set& a, int i) {
    Set r;
    r.reserve(a.size());
    for (int x : a)
      if (x != i) r.push_back(x);
    return r;
  }
  static size_t Size(const Set& a) { return a.size(); }
  template <class F>
  static void ForEach(const Set& a, F&& f) {
    for (int i : a) f(i);
  }
  struct Hash {
    size_t operator()(const Set& s) const {
      size_t h = s.size();
      for (int i : s) h = h * 1000003u ^ static_cast<size_t>(i);
      return h;
    }
  };
};

struct MaskSets {
  using Set = uint64_t;
  static constexpr int kMaxPeople = 64;
  static Set One(int i) { return uint64_t{1} << i; }
  static Set Union(Set a, Set b) { return a | b; }
  static Set Without(Set a, int i) { return a & ~One(i); }
  static size_t Size(Set a) { return static_cast<size_t>(std::popcount(a)); }
  template <class F>
  static void ForEach(Set a, F&& f) {
    for (; a != 0; a &= a - 1) f(std::countr_zero(a));
  }
  using Hash = std::hash<uint64_t>;
};

template <class S>
class OspaceSolver {
  using Set = typename S::Set;

 public:
  OspaceSolver(std::span<const io::GroupPerson> people, const GroupDetectionOptions& o,
               const Groups& previous)
      : people_(people),
        o_(o),
        vx_(people.size()),
        vy_(people.size()),
        previous_group_(people.size(), -1) {
    for (size_t i = 0; i < people.size(); ++i) {
      vx_[i] = people[i].x_m + o.stride_m * std::cos(people[i].theta_rad);
      vy_[i] = people[i].y_m + o.stride_m * std::sin(people[i].theta_rad);
    }
    if (o.temporal_bonus_m2 > 0) {
      std::map<int, int> group_of_id;
      for (size_t g = 0; g < previous.size(); ++g)
        for (int id : previous[g]) group_of_id[id] = static_cast<int>(g);
      for (size_t i = 0; i < people.size(); ++i) {
        const auto it = group_of_id.find(people[i].id);
        if (it != group_of_id.end()) previous_group_[i] = it->second;
      }
    }
  }

  Groups Solve() {
    const int n = static_cast<int>(people_.size());
    std::vector<Set> groups(n);
    std::vector<double> cost(n);
    for (int i = 0; i < n; ++i) {
      groups[i] = S::One(i);
      cost[i] = Cost(groups[i]);
    }
    constexpr double kEps = 1e-12;  // a move must lower E by more than rounding
    for (int step = 0; step < o_.max_moves; ++step) {
      double best = -kEps;
      int ba = -1, bb = -1, bi = -1;  // merge a and b, or move person bi from a to b
      const int k = static_cast<int>(groups.size());
      for (int a = 0; a < k; ++a)
        for (int b = a + 1; b < k; ++b) {
          const double d = Cost(S::Union(groups[a], groups[b])) - cost[a] - cost[b];
          if (d < best) best = d, ba = a, bb = b;
        }
      // Moves of one person out of a group of >= 2 (moving a singleton is a merge); b == k:
      // out alone.
      for (int a = 0; a < k; ++a) {
        if (S::Size(groups[a]) < 2) continue;
        S::ForEach(groups[a], [&](int i) {
          const double base = Cost(S::Without(groups[a], i)) - cost[a];
          for (int b = 0; b <= k; ++b) {
            if (b == a) continue;
            const double d = b == k ? base + Cost(S::One(i))
                                    : base + Cost(S::Union(groups[b], S::One(i))) - cost[b];
            if (d < best) best = d, ba = a, bb = b, bi = i;
          }
        });
      }
      if (ba < 0) break;  // no move lowers E: a local minimum
      if (bi < 0) {
        groups[ba] = S::Union(groups[ba], groups[bb]);
        cost[ba] = Cost(groups[ba]);
        groups.erase(groups.begin() + bb);
        cost.erase(cost.begin() + bb);
        continue;
      }
      groups[ba] = S::Without(groups[ba], bi);
      cost[ba] = Cost(groups[ba]);
      if (bb == k) {
        groups.push_back(S::One(bi));
        cost.push_back(Cost(S::One(bi)));
      } else {
        groups[bb] = S::Union(groups[bb], S::One(bi));
        cost[bb] = Cost(groups[bb]);
      }
    }
    Groups out;
    for (const Set& g : groups) {
      if (S::Size(g) < 2) continue;
      std::vector<int> ids;
      S::ForEach(g, [&](int i) { ids.push_back(people_[i].id); });
      out.push_back(std::move(ids));
    }
    return Canonical(std::move(out));
  }

 private:
  // mdl(G) at centre (cx, cy): mdl_m2 (k_ref / n)^gamma, n = people within the crowding
  // radius, at least 2.
  double Mdl(double cx, double cy) {
    if (o_.crowding_exponent == 0) return o_.mdl_m2;
    const double r2 = o_.crowding_radius_m * o_.crowding_radius_m;
    size_t n = 0;
    for (const auto& p : people_)
      if ((p.x_m - cx) * (p.x_m - cx) + (p.y_m - cy) * (p.y_m - cy) <= r2) ++n;
    n = std::max<size_t>(2, n);
    if (mdl_of_count_.empty()) mdl_of_count_.assign(people_.size() + 3, -1.0);
    double& m = mdl_of_count_[n];  // per count, computed once
    if (m < 0)
      m = o_.mdl_m2 *
          std::pow(o_.crowding_reference_people / static_cast<double>(n), o_.crowding_exponent);
    return m;
  }

  // The cost of one group, cached: mdl + vote scatter + visibility.
  double Cost(const Set& g) {
    const size_t size = S::Size(g);
    if (size == 0) return 0.0;
    const auto it = cache_.find(g);
    if (it != cache_.end()) return it->second;
    double cx = 0, cy = 0;
    S::ForEach(g, [&](int i) { cx += vx_[i], cy += vy_[i]; });
    cx /= static_cast<double>(size);
    cy /= static_cast<double>(size);
    double cost = Mdl(cx, cy);
    S::ForEach(
        g, [&](int i) { cost += (vx_[i] - cx) * (vx_[i] - cx) + (vy_[i] - cy) * (vy_[i] - cy); });
    if (o_.visibility_cost_m2 > 0 && size >= 2)
      S::ForEach(g, [&](int i) {
        if (Occluded(i, cx, cy)) cost += o_.visibility_cost_m2;
      });
    if (o_.temporal_bonus_m2 > 0) {
      int kept = 0;
      S::ForEach(g, [&](int a) {
        S::ForEach(g, [&](int b) {
          if (b > a && previous_group_[a] >= 0 && previous_group_[a] == previous_group_[b]) ++kept;
        });
      });
      cost -= o_.temporal_bonus_m2 * kept;
    }
    if (size >= 2 && o_.max_heading_offset_rad < std::numbers::pi) {
      bool away = false;
      S::ForEach(g, [&](int i) { away = away || FacesAway(i, cx, cy); });
      if (away) cost = std::numeric_limits<double>::infinity();
    }
    cache_.emplace(g, cost);
    return cost;
  }

  // Person i's heading is more than max_heading_offset_rad from the direction to (cx, cy).
  bool FacesAway(int i, double cx, double cy) const {
    const auto& p = people_[i];
    const double dx = cx - p.x_m, dy = cy - p.y_m;
    if (dx == 0 && dy == 0) return false;
    return std::abs(geometry::WrapToPi(std::atan2(dy, dx) - p.theta_rad)) >
           o_.max_heading_offset_rad;
  }

  // Another person of the frame stands between person i and (cx, cy), within body_radius_m of
  // the line of sight.
  bool Occluded(int i, double cx, double cy) const {
    const auto& p = people_[i];
    const double sx = cx - p.x_m, sy = cy - p.y_m;
    const double len = std::hypot(sx, sy);
    if (len == 0) return false;
    const double ux = sx / len, uy = sy / len;
    for (size_t j = 0; j < people_.size(); ++j) {
      if (static_cast<int>(j) == i) continue;
      const double qx = people_[j].x_m - p.x_m, qy = people_[j].y_m - p.y_m;
      const double along = qx * ux + qy * uy;
      if (along <= 0 || along >= len) continue;
      if (std::abs(qx * uy - qy * ux) < o_.body_radius_m) return true;
    }
    return false;
  }

  std::span<const io::GroupPerson> people_;
  const GroupDetectionOptions& o_;
  std::vector<double> vx_, vy_;      // votes, metres
  std::vector<int> previous_group_;  // per person: group index in the previous frame, or -1
  std::unordered_map<Set, double, typename S::Hash> cache_;
  std::vector<double> mdl_of_count_;  // Mdl's value per count of people around (-1: not yet)
};

}  // namespace

std::string_view GroupMethodName(GroupMethod m) {
  switch (m) {
    case GroupMethod::kProximity:
      return "proximity";
    case GroupMethod::kOspace:
      return "ospace";
  }
  return "?";
}

GroupMethod ParseGroupMethod(std::string_view name) {
  if (name == "proximity") return GroupMethod::kProximity;
  if (name == "ospace") return GroupMethod::kOspace;
  throw ConfigError(internal::Concat("unknown group detection method '", name,
                                     "' (expected proximity or ospace)"));
}

void GroupDetectionOptions::Check() const {
  HSM_CHECK(method == GroupMethod::kProximity || method == GroupMethod::kOspace, ConfigError,
            "group detection method must be proximity or ospace, got ", static_cast<int>(method));
  proximity.Check();
  HSM_CHECK(
      std::isfinite(proximity_threshold) && proximity_threshold > 0 && proximity_threshold <= 1,
      ConfigError, "group detection proximity_threshold must be in (0, 1], got ",
      proximity_threshold);
  HSM_CHECK(std::isfinite(stride_m) && stride_m > 0, ConfigError,
            "group detection stride_m must be a positive number of metres, got ", stride_m);
  HSM_CHECK(std::isfinite(mdl_m2) && mdl_m2 > 0, ConfigError,
            "group detection mdl_m2 must be a positive number of square metres, got ", mdl_m2);
  HSM_CHECK(std::isfinite(crowding_exponent) && crowding_exponent >= 0, ConfigError,
            "group detection crowding_exponent must be >= 0, got ", crowding_exponent);
  HSM_CHECK(std::isfinite(crowding_radius_m) && crowding_radius_m > 0, ConfigError,
            "group detection crowding_radius_m must be a positive number of metres, got ",
            crowding_radius_m);
  HSM_CHECK(std::isfinite(crowding_reference_people) && crowding_reference_people >= 1, ConfigError,
            "group detection crowding_reference_people must be >= 1, got ",
            crowding_reference_people);
  HSM_CHECK(std::isfinite(visibility_cost_m2) && visibility_cost_m2 >= 0, ConfigError,
            "group detection visibility_cost_m2 must be >= 0 square metres, got ",
            visibility_cost_m2);
  HSM_CHECK(std::isfinite(body_radius_m) && body_radius_m > 0, ConfigError,
            "group detection body_radius_m must be a positive number of metres, got ",
            body_radius_m);
  HSM_CHECK(std::isfinite(max_heading_offset_rad) && max_heading_offset_rad > 0 &&
                max_heading_offset_rad <= std::numbers::pi,
            ConfigError, "group detection max_heading_offset_rad must be in (0, pi] radians, got ",
            max_heading_offset_rad);
  HSM_CHECK(max_moves > 0, ConfigError, "group detection max_moves must be > 0, got ", max_moves);
  HSM_CHECK(std::isfinite(temporal_bonus_m2) && temporal_bonus_m2 >= 0, ConfigError,
            "group detection temporal_bonus_m2 must be >= 0 square metres, got ",
            temporal_bonus_m2);
  HSM_CHECK(heading_smoothing_frames >= 1 && heading_smoothing_frames <= 1000, ConfigError,
            "group detection heading_smoothing_frames must be in 1..1000, got ",
            heading_smoothing_frames);
}

Json GroupDetectionOptions::ToJson() const {
  // FullJson's fields of the chosen method only, the proximity scales flat.
  Json j = FullJson();
  const Json prox = j["proximity"];
  j.erase("proximity");
  j.erase("max_moves");
  if (method == GroupMethod::kProximity) {
    Json out = {{"method", j["method"]}, {"proximity_threshold", j["proximity_threshold"]}};
    out["sigma_d_m"] = prox["sigma_d_m"];
    out["sigma_a_rad"] = prox["sigma_a_rad"];
    return out;
  }
  j.erase("proximity_threshold");
  return j;
}

Json GroupDetectionOptions::FullJson() const {
  Json j;
  j["method"] = std::string(GroupMethodName(method));
  j["proximity"] = {{"sigma_d_m", proximity.sigma_d_m}, {"sigma_a_rad", proximity.sigma_a_rad}};
  j["proximity_threshold"] = proximity_threshold;
  j["stride_m"] = stride_m;
  j["mdl_m2"] = mdl_m2;
  j["crowding_exponent"] = crowding_exponent;
  j["crowding_radius_m"] = crowding_radius_m;
  j["crowding_reference_people"] = crowding_reference_people;
  j["visibility_cost_m2"] = visibility_cost_m2;
  j["body_radius_m"] = body_radius_m;
  j["max_heading_offset_rad"] = max_heading_offset_rad;
  j["max_moves"] = max_moves;
  j["temporal_bonus_m2"] = temporal_bonus_m2;
  j["heading_smoothing_frames"] = heading_smoothing_frames;
  return j;
}

std::string GroupDetectionOptions::Describe() const {
  if (method == GroupMethod::kProximity)
    return internal::Concat("proximity sigma_d=", proximity.sigma_d_m,
                            " m, sigma_a=", proximity.sigma_a_rad,
                            " rad, threshold=", proximity_threshold);
  std::string s = internal::Concat("ospace stride=", stride_m, " m, mdl=", mdl_m2, " m2");
  if (crowding_exponent > 0)
    s += internal::Concat(", crowding=", crowding_exponent, " (", crowding_radius_m, " m, ",
                          crowding_reference_people, " people)");
  if (visibility_cost_m2 > 0)
    s += internal::Concat(", visibility=", visibility_cost_m2, " m2 (", body_radius_m, " m)");
  if (max_heading_offset_rad < std::numbers::pi)
    s += internal::Concat(", max heading offset=", max_heading_offset_rad, " rad");
  if (temporal_bonus_m2 > 0) s += internal::Concat(", temporal=", temporal_bonus_m2, " m2");
  if (heading_smoothing_frames > 1)
    s += internal::Concat(", headings over ", heading_smoothing_frames, " frames");
  return s;
}

Groups DetectGroups(std::span<const io::GroupPerson> people, const GroupDetectionOptions& options) {
  return DetectGroups(people, options, Groups{});
}

Groups DetectGroups(std::span<const io::GroupPerson> people, const GroupDetectionOptions& options,
                    const Groups& previous) {
  options.Check();
  std::set<int> ids;
  for (const auto& p : people) {
    HSM_CHECK(ids.insert(p.id).second, DataError, "group detection: person id ", p.id,
              " appears twice in the frame");
    HSM_CHECK(std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.theta_rad), DataError,
              "group detection: person ", p.id, " has a non-finite pose");
  }
  if (people.size() < 2) return {};
  if (options.method == GroupMethod::kProximity) return DetectByProximity(people, options);
  if (people.size() <= MaskSets::kMaxPeople)
    return OspaceSolver<MaskSets>(people, options, previous).Solve();
  return OspaceSolver<VectorSets>(people, options, previous).Solve();
}

bool SamePeople(std::span<const io::GroupPerson> a, std::span<const io::GroupPerson> b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const io::GroupPerson& p, const io::GroupPerson& q) {
                      return p.id == q.id && p.x_m == q.x_m && p.y_m == q.y_m &&
                             p.theta_rad == q.theta_rad;
                    });
}

GroupSequenceDetector::GroupSequenceDetector(const GroupDetectionOptions& options)
    : options_(options) {
  options_.Check();
}

const Groups& GroupSequenceDetector::Next(std::span<const io::GroupPerson> people) {
  const int window = options_.heading_smoothing_frames;
  std::span<const io::GroupPerson> input = people;  // what the detector sees
  std::vector<io::GroupPerson> smoothed;
  if (window > 1) {
    // Smoothed headings: circular mean over each person's latest `window` frames. Once a
    // frame has repeated its predecessor window - 1 times in a row, every window holds the same
    // headings and the input equals the last one: skip the arithmetic, reuse below.
    unchanged_ = SamePeople(people, raw_) ? unchanged_ + 1 : 0;
    raw_.assign(people.begin(), people.end());
    if (unchanged_ >= window && started_) {
      input = people_;
    } else {
      smoothed = raw_;
      input = smoothed;
      ++frame_;
      for (io::GroupPerson& p : smoothed) {
        Track& track = headings_[p.id];
        if (track.seen != frame_ - 1) track.window.clear();  // absent last frame: start again
        track.seen = frame_;
        track.window.emplace_back(std::sin(p.theta_rad), std::cos(p.theta_rad));
        if (static_cast<int>(track.window.size()) > window)
          track.window.erase(track.window.begin());
        double s = 0, c = 0;
        for (const auto& [sa, ca] : track.window) {
          s += sa;
          c += ca;
        }
        if (track.window.size() > 1 && std::hypot(s, c) > 1e-9) p.theta_rad = std::atan2(s, c);
      }
      std::erase_if(headings_, [&](const auto& kv) { return kv.second.seen != frame_; });
    }
  }
  // The inputs of this call are (input, last_); the last solve's were (people_, prior_).
  if (started_ && SamePeople(input, people_) && last_ == prior_) {
    ++reused_;
    return last_;
  }
  Groups g = DetectGroups(input, options_, last_);
  prior_ = std::move(last_);
  last_ = std::move(g);
  if (input.data() != people_.data()) people_.assign(input.begin(), input.end());
  started_ = true;
  ++solved_;
  return last_;
}

std::vector<Groups> DetectGroupsSequence(const io::GroupSequence& seq,
                                         const GroupDetectionOptions& options, long frames) {
  const size_t n =
      frames < 0 ? seq.frames.size() : std::min(seq.frames.size(), static_cast<size_t>(frames));
  GroupSequenceDetector detector(options);
  std::vector<Groups> out;
  out.reserve(n);
  for (size_t k = 0; k < n; ++k) out.push_back(detector.Next(seq.frames[k].people));
  return out;
}

GroupDetectionOptions ReadGroupDetectionOptions(const Config& c) {
  GroupDetectionOptions o;
  std::string method(GroupMethodName(o.method));
  if (c.Get("method", &method)) o.method = ParseGroupMethod(method);
  const Config p = c.Child("proximity");
  p.Get("sigma_d_m", &o.proximity.sigma_d_m);
  p.Get("sigma_a_rad", &o.proximity.sigma_a_rad);
  c.Get("proximity_threshold", &o.proximity_threshold);
  c.Get("stride_m", &o.stride_m);
  c.Get("mdl_m2", &o.mdl_m2);
  c.Get("crowding_exponent", &o.crowding_exponent);
  c.Get("crowding_radius_m", &o.crowding_radius_m);
  c.Get("crowding_reference_people", &o.crowding_reference_people);
  c.Get("visibility_cost_m2", &o.visibility_cost_m2);
  c.Get("body_radius_m", &o.body_radius_m);
  c.Get("max_heading_offset_rad", &o.max_heading_offset_rad);
  c.Get("max_moves", &o.max_moves);
  c.Get("temporal_bonus_m2", &o.temporal_bonus_m2);
  c.Get("heading_smoothing_frames", &o.heading_smoothing_frames);
  o.Check();
  return o;
}

}  // namespace hsm::perception
