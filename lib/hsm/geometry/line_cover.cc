#include "hsm/geometry/line_cover.h"

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <utility>

#include "hsm/core/error.h"

namespace hsm::geometry {

namespace {

constexpr double kEps = 1e-9;          // metres: rounding slack on the tolerance
constexpr double kCoincident = 1e-12;  // metres: closer points are one position

// std::popcount compiles to a libgcc call without -mpopcnt (the default x86-64 target): inline
// SWAR instead, the hot operation of the search.
inline int PopCount(uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555ULL);
  x = (x & 0x3333333333333333ULL) + ((x >> 2) & 0x3333333333333333ULL);
  x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0FULL;
  return static_cast<int>((x * 0x0101010101010101ULL) >> 56);
}

// The line {q : normal . q = offset}, |normal| = 1, in centred coordinates.
struct RawLine {
  Eigen::Vector2d normal;
  double offset;
};

// The candidate lines of the pair (a, b): the outer common tangents of the delta-circles around
// them and, when they are >= 2 delta apart, the inner ones; one line through a coincident pair.
void PairLines(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double delta,
               std::vector<RawLine>& out) {
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  if (len < kCoincident) {  // any line through them: the horizontal one
    out.push_back({Eigen::Vector2d::UnitY(), a.y()});
    return;
  }
  const Eigen::Vector2d u = d / len;
  const Eigen::Vector2d n(-u.y(), u.x());
  const double c = n.dot(a);
  out.push_back({n, c + delta});
  if (delta == 0) return;  // the other tangents are all the line through a and b
  out.push_back({n, c - delta});
  if (len < 2 * delta) return;
  // Inner tangents: through the midpoint, at +-alpha from ab with (len / 2) sin(alpha) = delta.
  const Eigen::Vector2d m = 0.5 * (a + b);
  const double s = 2 * delta / len;
  const double co = std::sqrt(std::max(0.0, 1 - s * s));
  for (const double sign : {1.0, -1.0}) {
    const Eigen::Vector2d v(co * u.x() - sign * s * u.y(), sign * s * u.x() + co * u.y());
    const Eigen::Vector2d nn(-v.y(), v.x());
    out.push_back({nn, nn.dot(m)});
  }
}

Line ToLine(const RawLine& r, const Eigen::Vector2d& centre) {
  return {centre + r.normal * r.offset, Eigen::Vector2d(r.normal.y(), -r.normal.x())};
}

void CheckPoints(std::span<const Eigen::Vector2d> points) {
  for (size_t i = 0; i < points.size(); ++i)
    HSM_CHECK(points[i].allFinite(), DataError, "MinLineCover: point ", i, " is not finite (",
              points[i].x(), ", ", points[i].y(), ")");
}

// The points relative to the centre of their bounding box (better rounding far from the origin).
std::vector<Eigen::Vector2d> Centred(std::span<const Eigen::Vector2d> points,
                                     Eigen::Vector2d& centre) {
  Eigen::Vector2d lo = points[0], hi = points[0];
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  centre = 0.5 * (lo + hi);
  std::vector<Eigen::Vector2d> q(points.size());
  for (size_t i = 0; i < points.size(); ++i) q[i] = points[i] - centre;
  return q;
}

// ---- Exact path: n <= 64, covered sets as bitmasks. ----

class BranchAndBound {
 public:
  // `sets`: the candidate masks, none inside another; together they cover `all`.
  BranchAndBound(const std::vector<uint64_t>& sets, uint64_t all, long node_limit)
      : sets_(sets), all_(all), node_limit_(node_limit) {
    size_.resize(sets.size());
    stamp_.assign(sets.size(), 0);
    load_.resize(sets.size());
    left_.resize(sets.size());
    for (size_t i = 0; i < sets.size(); ++i) size_[i] = PopCount(sets[i]);
    for (int e = 0; e < 64; ++e) {
      if (!((all >> e) & 1)) continue;
      for (size_t i = 0; i < sets.size(); ++i)
        if ((sets[i] >> e) & 1) cover_[e].push_back(static_cast<int>(i));
      std::stable_sort(cover_[e].begin(), cover_[e].end(),
                       [&](int a, int b) { return size_[a] > size_[b]; });
      order_.push_back(e);
    }
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
      const int ma = size_[cover_[a][0]], mb = size_[cover_[b][0]];
      return ma != mb ? ma > mb : cover_[a].size() > cover_[b].size();
    });
  }

  // Runs the search; false when the node limit stopped it (best() is then only an upper bound).
  bool Run() {
    best_pick_ = Greedy();
    best_ = static_cast<int>(best_pick_.size());
    memo_.reserve(256);
    Search(all_, 0);
    return !aborted_;
  }
  const std::vector<int>& best() const { return best_pick_; }
  long nodes() const { return nodes_; }

 private:
  std::vector<int> Greedy() const {
    std::vector<int> pick;
    for (uint64_t u = all_; u;) {
      int bi = -1, bc = 0;
      for (size_t i = 0; i < sets_.size(); ++i) {
        const int c = PopCount(sets_[i] & u);
        if (c > bc) bc = c, bi = static_cast<int>(i);
      }
      pick.push_back(bi);
      u &= ~sets_[bi];
    }
    return pick;
  }

  void Search(uint64_t u, int depth) {
    if (u == 0) {
      if (depth < best_) best_ = depth, best_pick_ = stack_;
      return;
    }
    if (depth + 1 >= best_ || aborted_) return;
    if (++nodes_ > node_limit_) {
      aborted_ = true;
      return;
    }
    const auto [it, inserted] = memo_.try_emplace(u, depth);
    if (!inserted) {
      if (it->second <= depth) return;
      it->second = depth;
    }
    // Bound: each uncovered point e costs at least 1 / (the most of U a line through e covers).
    // Also picks the uncovered point on the fewest candidate lines.
    double lb = 0;
    int pick = -1;
    for (uint64_t r = u; r; r &= r - 1) {
      const int e = std::countr_zero(r);
      int m = 0;
      for (const int ci : cover_[e]) {
        if (size_[ci] <= m) break;  // sorted by size: no later one does better
        m = std::max(m, PopCount(sets_[ci] & u));
      }
      lb += 1.0 / m;
      if (pick < 0 || cover_[e].size() < cover_[pick].size()) pick = e;
    }
    if (depth + static_cast<int>(std::ceil(lb - 1e-9)) >= best_) return;
    if (depth + static_cast<int>(std::ceil(DualBound(u) - 1e-9)) >= best_) return;
    // Branch on the lines through `pick`, restricted to U, maximal ones only, largest first.
    struct Option {
      uint64_t covers;  // the line's points in U
      int size;         // their number
      int line;         // index in sets_
    };
    std::vector<Option> options;
    options.reserve(cover_[pick].size());
    for (const int ci : cover_[pick]) {
      const uint64_t r = sets_[ci] & u;
      options.push_back({r, PopCount(r), ci});
    }
    std::stable_sort(options.begin(), options.end(),
                     [](const Option& a, const Option& b) { return a.size > b.size; });
    size_t kept = 0;
    for (size_t i = 0; i < options.size(); ++i) {
      bool inside = false;
      for (size_t j = 0; j < kept && !inside; ++j)
        inside = (options[i].covers & ~options[j].covers) == 0;
      if (!inside) options[kept++] = options[i];
    }
    options.resize(kept);
    for (const Option& op : options) {
      stack_.push_back(op.line);
      Search(u & ~op.covers, depth + 1);
      stack_.pop_back();
      if (aborted_) return;
    }
  }

  // A stronger bound, a feasible dual of the covering LP (every line's points sum to <= 1):
  // water-filling, each uncovered point takes the smallest fair share (1 - load) / (points left)
  // over its lines. Shares never fall below 1 / |c & U|, so it is >= the per-point bound. Points
  // go in order_: on the largest lines first, then on the most lines (fewest nodes in trials).
  double DualBound(uint64_t u) {
    ++stamp_now_;
    double total = 0;
    for (const int e : order_) {
      if (!((u >> e) & 1)) continue;
      double y = 1;
      for (const int ci : cover_[e]) {
        if (stamp_[ci] != stamp_now_) {
          stamp_[ci] = stamp_now_;
          load_[ci] = 0;
          left_[ci] = PopCount(sets_[ci] & u);
        }
        y = std::min(y, (1 - load_[ci]) / left_[ci]);
      }
      for (const int ci : cover_[e]) load_[ci] += y, --left_[ci];
      total += y;
    }
    return total;
  }

  const std::vector<uint64_t>& sets_;
  std::vector<long> stamp_;
  std::vector<double> load_;
  std::vector<int> left_;
  long stamp_now_ = 0;
  std::vector<int> order_;  // the points, for DualBound
  uint64_t all_;
  long node_limit_;
  std::vector<int> size_;
  std::vector<int> cover_[64];  // candidates containing each point, largest first
  std::unordered_map<uint64_t, int> memo_;
  std::vector<int> stack_;
  std::vector<int> best_pick_;
  int best_ = INT_MAX;
  long nodes_ = 0;
  bool aborted_ = false;
};

LineCover ExactCover(const std::vector<Eigen::Vector2d>& q, const Eigen::Vector2d& centre,
                     const LineCoverOptions& o) {
  const int n = static_cast<int>(q.size());
  const double delta = o.tolerance_m;
  const double tol = delta + kEps;
  std::vector<RawLine> raw;
  raw.reserve(n == 1 ? 1 : 2 * n * (n - 1));
  if (n == 1) raw.push_back({Eigen::Vector2d::UnitY(), q[0].y()});
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) PairLines(q[i], q[j], delta, raw);
  // Masks; keep one line per distinct mask, then drop masks strictly inside another.
  struct Covered {
    uint64_t mask;  // the points within tol of the line
    int size;       // their number
    int line;       // index in raw
  };
  std::vector<Covered> masks(raw.size());
  for (size_t k = 0; k < raw.size(); ++k) {
    uint64_t m = 0;
    for (int i = 0; i < n; ++i)
      if (std::abs(raw[k].normal.dot(q[i]) - raw[k].offset) <= tol) m |= uint64_t{1} << i;
    masks[k] = {m, PopCount(m), static_cast<int>(k)};
  }
  std::sort(masks.begin(), masks.end(), [](const Covered& a, const Covered& b) {
    return a.size != b.size   ? a.size > b.size
           : a.mask != b.mask ? a.mask < b.mask
                              : a.line < b.line;
  });
  std::vector<uint64_t> sets;
  std::vector<int> set_line;
  for (size_t k = 0; k < masks.size(); ++k) {
    if (k > 0 && masks[k].mask == masks[k - 1].mask) continue;
    bool inside = false;
    for (size_t j = 0; j < sets.size() && !inside; ++j) inside = (masks[k].mask & ~sets[j]) == 0;
    if (!inside) sets.push_back(masks[k].mask), set_line.push_back(masks[k].line);
  }
  const uint64_t all = n == 64 ? ~uint64_t{0} : (uint64_t{1} << n) - 1;
  BranchAndBound bb(sets, all, o.node_limit);
  const bool exact = bb.Run();

  LineCover out;
  out.exact = exact;
  out.nodes = bb.nodes();
  uint64_t assigned = 0;
  for (const int s : bb.best()) {
    const uint64_t mine = sets[s] & ~assigned;
    assigned |= mine;
    std::vector<int> idx;
    for (uint64_t r = mine; r; r &= r - 1) idx.push_back(std::countr_zero(r));
    out.lines.push_back(std::move(idx));
    out.line_params.push_back(ToLine(raw[set_line[s]], centre));
  }
  out.n_lines = static_cast<int>(out.lines.size());
  return out;
}

// ---- Greedy path: lazy greedy set cover over candidate lines, no masks. ----

LineCover GreedyCover(const std::vector<Eigen::Vector2d>& q, const Eigen::Vector2d& centre,
                      const LineCoverOptions& o) {
  const int n = static_cast<int>(q.size());
  const double delta = o.tolerance_m;
  const double tol = delta + kEps;
  // Pairs: all of them, or each point with its k nearest (each unordered pair once).
  std::vector<std::pair<int, int>> pairs;
  if (n <= o.greedy_all_pairs_max_people) {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) pairs.emplace_back(i, j);
  } else if (n >= 2) {
    const int k = std::min(o.greedy_neighbours, n - 1);
    std::vector<std::pair<double, int>> d(n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) d[j] = {j == i ? INFINITY : (q[j] - q[i]).squaredNorm(), j};
      std::nth_element(d.begin(), d.begin() + (k - 1), d.end());
      for (int t = 0; t < k; ++t)
        pairs.emplace_back(std::min(i, d[t].second), std::max(i, d[t].second));
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  }
  std::vector<RawLine> raw;
  raw.reserve(4 * pairs.size());
  for (const auto& [i, j] : pairs) PairLines(q[i], q[j], delta, raw);

  // Coordinates of the uncovered points, compacted after each pick.
  std::vector<double> ux(n), uy(n);
  std::vector<int> uidx(n);
  for (int i = 0; i < n; ++i) ux[i] = q[i].x(), uy[i] = q[i].y(), uidx[i] = i;
  auto count = [&](const RawLine& l) {
    const double nx = l.normal.x(), ny = l.normal.y(), c = l.offset;
    int cnt = 0;
    const size_t m = uidx.size();
    for (size_t t = 0; t < m; ++t) cnt += std::abs(nx * ux[t] + ny * uy[t] - c) <= tol;
    return cnt;
  };
  // Max-heap on (count, -index): counts only ever shrink, so a popped entry whose fresh count
  // still beats the next stale one is the best line.
  using Item = std::pair<int, int>;  // (count, -line index)
  std::priority_queue<Item> heap;
  for (size_t k = 0; k < raw.size(); ++k) {
    const int c = count(raw[k]);
    if (c > 0) heap.emplace(c, -static_cast<int>(k));
  }
  LineCover out;
  out.exact = false;
  while (!uidx.empty() && !heap.empty()) {
    const auto [stale, neg] = heap.top();
    heap.pop();
    const RawLine& l = raw[-neg];
    const int c = count(l);
    if (c == 0) continue;
    if (!heap.empty() && c < heap.top().first) {
      heap.emplace(c, neg);
      continue;
    }
    std::vector<int> idx;
    size_t w = 0;
    for (size_t t = 0; t < uidx.size(); ++t) {
      if (std::abs(l.normal.x() * ux[t] + l.normal.y() * uy[t] - l.offset) <= tol) {
        idx.push_back(uidx[t]);
      } else {
        ux[w] = ux[t], uy[w] = uy[t], uidx[w] = uidx[t];
        ++w;
      }
    }
    ux.resize(w), uy.resize(w), uidx.resize(w);
    std::sort(idx.begin(), idx.end());
    out.lines.push_back(std::move(idx));
    out.line_params.push_back(ToLine(l, centre));
  }
  for (const int i : uidx) {  // not reached in practice: every point has a pair line
    out.lines.push_back({i});
    out.line_params.push_back({centre + q[i], Eigen::Vector2d::UnitX()});
  }
  out.n_lines = static_cast<int>(out.lines.size());
  return out;
}

}  // namespace

void LineCoverOptions::Check() const {
  HSM_CHECK(std::isfinite(tolerance_m) && tolerance_m >= 0, ConfigError,
            "line_cover.tolerance_m must be finite and >= 0 metres, got ", tolerance_m);
  HSM_CHECK(exact_max_people >= 0 && exact_max_people <= 64, ConfigError,
            "line_cover.exact_max_people must be in [0, 64], got ", exact_max_people);
  HSM_CHECK(node_limit >= 1, ConfigError, "line_cover.node_limit must be >= 1, got ", node_limit);
  HSM_CHECK(greedy_all_pairs_max_people >= 0, ConfigError,
            "line_cover.greedy_all_pairs_max_people must be >= 0, got ",
            greedy_all_pairs_max_people);
  HSM_CHECK(greedy_neighbours >= 1, ConfigError, "line_cover.greedy_neighbours must be >= 1, got ",
            greedy_neighbours);
}

double DistanceToLine(const Line& line, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = q - line.point;
  return std::abs(line.direction.x() * d.y() - line.direction.y() * d.x()) / line.direction.norm();
}

LineCover MinLineCover(std::span<const Eigen::Vector2d> points, const LineCoverOptions& o) {
  o.Check();
  CheckPoints(points);
  if (points.empty()) return {};
  Eigen::Vector2d centre;
  const std::vector<Eigen::Vector2d> q = Centred(points, centre);
  if (static_cast<int>(points.size()) <= o.exact_max_people) return ExactCover(q, centre, o);
  return GreedyCover(q, centre, o);
}

std::vector<Line> CandidateLines(std::span<const Eigen::Vector2d> points, double tolerance_m) {
  LineCoverOptions o;
  o.tolerance_m = tolerance_m;
  o.Check();
  CheckPoints(points);
  if (points.empty()) return {};
  Eigen::Vector2d centre;
  const std::vector<Eigen::Vector2d> q = Centred(points, centre);
  std::vector<RawLine> raw;
  if (q.size() == 1) raw.push_back({Eigen::Vector2d::UnitY(), q[0].y()});
  for (size_t i = 0; i < q.size(); ++i)
    for (size_t j = i + 1; j < q.size(); ++j) PairLines(q[i], q[j], tolerance_m, raw);
  std::vector<Line> lines;
  lines.reserve(raw.size());
  for (const auto& r : raw) lines.push_back(ToLine(r, centre));
  return lines;
}

double Orderliness(int n_people, int n_lines) {
  HSM_CHECK(n_people >= 0, DataError, "Orderliness: n_people must be >= 0, got ", n_people);
  if (n_people == 0) return 0;
  HSM_CHECK(n_lines >= 1 && n_lines <= n_people, DataError,
            "Orderliness: n_lines must be in [1, n_people = ", n_people, "], got ", n_lines);
  // Thesis eq. 2.15: the C(N_ppl, 2) pairs of people per line.
  const double pairs = 0.5 * static_cast<double>(n_people) * (n_people - 1);
  return pairs / n_lines;
}

double Orderliness(std::span<const Eigen::Vector2d> points, const LineCoverOptions& o) {
  return Orderliness(static_cast<int>(points.size()), MinLineCover(points, o).n_lines);
}

}  // namespace hsm::geometry
