#pragma once
// Minimum line cover of people's ground positions and the orderliness of a group (thesis
// eq. 2.15): ord = C(N_ppl, 2) / N_line, N_line the fewest straight lines such that every person
// lies within tolerance_m (delta) of one of them. A person left alone is a degenerate line (any
// line through one point), so N_line <= N_ppl.
//
// Exactness. A strip of half-width delta covering a set S of >= 2 points can be translated and
// rotated, keeping S covered, until two points of S lie on its boundary: on the same side (the
// centre line is an outer common tangent of the two delta-circles, parallel to the pair, offset
// +-delta) or on opposite sides (an inner common tangent, crossing between them; only when the
// pair is >= 2 delta apart). So the candidate lines are those <= 4 tangents per pair of distinct
// points; a pair of coincident points (< 1e-12 m apart) gives one line through them. Each
// candidate covers the points within delta + 1e-9 m of it. Duplicate covered sets and sets
// strictly inside another are dropped; the minimum cover over the rest is the minimum line cover
// for the stated definition, not only over lines through two points.
//
// Search (n <= exact_max_people <= 64, 64-bit masks): branch and bound. At a node (the mask of
// uncovered points U) it branches on the uncovered point on the fewest candidate lines, over
// those lines restricted to U, deduplicated, those inside another dropped, largest first.
// Bounds: depth + ceil(sum over e in U of 1 / max_{c contains e} |c & U|), then depth + ceil(a
// water-filled feasible dual of the covering LP) (each chosen line contributes at most 1 to either
// sum); a greedy cover is the first incumbent; a hash map U -> smallest depth seen prunes
// repeated states.
// Beyond exact_max_people, or when node_limit nodes were visited, the result is the best cover
// found (greedy at worst) with exact = false.
//
// Complexity, n people. Exact path: O(n^3) to build the <= 2 n (n - 1) candidates and their masks,
// O(M^2) worst case to drop dominated ones (M candidates), then at most node_limit nodes of
// O(sum of candidate sizes + b^2) each (b the branching candidates), a few microseconds.
// Measured on random rooms (delta 0.3 m; bench/line_cover_bench.cc, tests): 16 and 24 people
// well under 1 ms; 48 people tens of ms; 56-64 people may need more than the default node limit.
// Greedy path (lazy greedy set cover): candidates from every pair when
// n <= greedy_all_pairs_max_people, O(n^3); beyond, from each person's greedy_neighbours nearest
// people only, O(n^2 (1 + k)) with k = greedy_neighbours (plus the lazy re-counts, O(n) each):
// ~20 ms for 500 people in a 20 m x 20 m hall, ~0.25 s for 2000 in 40 m x 40 m.
#include <Eigen/Core>
#include <span>
#include <vector>

namespace hsm::geometry {

struct LineCoverOptions {
  // delta: a person is on a line when within this distance of it, metres; finite, >= 0.
  double tolerance_m = 0.3;
  // Exact branch and bound up to this many people (0..64: bitmasks); greedy beyond. 32 (office
  // groups and meetings) stays exact within ~1 000 nodes (~2 ms) on random rooms; 48 is still
  // exact within the default node limit but can take ~50 ms.
  int exact_max_people = 32;
  // Branch-and-bound nodes before giving up exactness (the best cover found is returned); >= 1.
  // 100000 nodes: a few hundred ms at worst.
  long node_limit = 100000;
  // Greedy path: candidate lines from every pair of people up to this many people (>= 0) ...
  int greedy_all_pairs_max_people = 256;
  // ... and beyond, only from pairs of a person and one of its k nearest people (>= 1).
  int greedy_neighbours = 16;
  void Check() const;  // throws ConfigError naming the bad field and value
};

// A straight line: point + t * direction.
struct Line {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();       // metres
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // unit vector
};

// Distance from q to the line, metres.
double DistanceToLine(const Line& line, const Eigen::Vector2d& q);

struct LineCover {
  int n_lines = 0;                      // N_line of eq. 2.15
  std::vector<std::vector<int>> lines;  // point indices per line, ascending; each point in one
  std::vector<Line> line_params;        // line k: every point of lines[k] within delta + 1e-9 m
  bool exact = true;                    // n_lines is the minimum
  long nodes = 0;                       // branch-and-bound nodes visited (0 when not searched)
};

// The fewest lines covering `points` (ground positions, metres) within o.tolerance_m; empty
// input gives 0 lines. Throws ConfigError on bad options, DataError on a non-finite point.
LineCover MinLineCover(std::span<const Eigen::Vector2d> points, const LineCoverOptions& o = {});

// Every candidate line of the exact search before deduplication: the <= 4 common tangents of the
// delta-circles of each pair of points (one line through a coincident pair), in pair order; one
// line through the point when there is exactly one. For tests and baselines.
std::vector<Line> CandidateLines(std::span<const Eigen::Vector2d> points, double tolerance_m);

// Thesis eq. 2.15: C(n_people, 2) / n_lines; 0 for 0 people. Throws DataError unless
// n_people >= 0 and 1 <= n_lines <= n_people (n_lines is ignored when n_people is 0).
double Orderliness(int n_people, int n_lines);
// Eq. 2.15 with N_line = MinLineCover(points, o).n_lines.
double Orderliness(std::span<const Eigen::Vector2d> points, const LineCoverOptions& o = {});

}  // namespace hsm::geometry
