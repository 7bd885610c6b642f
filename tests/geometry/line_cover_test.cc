#include "hsm/geometry/line_cover.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/distribution.h"
#include "hsm/core/error.h"

namespace hsm::geometry {
namespace {

using Points = std::vector<Eigen::Vector2d>;

Points Random(int n, double side_m, uint64_t seed) {
  Rng rng(seed);
  Points p(n);
  for (auto& q : p) q = {side_m * rng.Uniform01(), side_m * rng.Uniform01()};
  return p;
}

// A valid cover: a partition of the points into lines, each within delta (+ 1e-9) of its line.
::testing::AssertionResult ValidCover(const Points& p, const LineCover& c, double delta) {
  if (c.n_lines != static_cast<int>(c.lines.size()) || c.lines.size() != c.line_params.size())
    return ::testing::AssertionFailure() << "sizes differ: n_lines " << c.n_lines;
  std::vector<int> seen(p.size(), 0);
  for (size_t k = 0; k < c.lines.size(); ++k) {
    if (c.lines[k].empty()) return ::testing::AssertionFailure() << "line " << k << " is empty";
    if (std::abs(c.line_params[k].direction.norm() - 1) > 1e-12)
      return ::testing::AssertionFailure() << "line " << k << " direction is not a unit vector";
    for (const int i : c.lines[k]) {
      if (i < 0 || i >= static_cast<int>(p.size()))
        return ::testing::AssertionFailure() << "bad index " << i;
      ++seen[i];
      const double d = DistanceToLine(c.line_params[k], p[i]);
      if (d > delta + 1e-9)
        return ::testing::AssertionFailure()
               << "point " << i << " is " << d << " m from line " << k;
    }
  }
  for (size_t i = 0; i < p.size(); ++i)
    if (seen[i] != 1)
      return ::testing::AssertionFailure() << "point " << i << " is in " << seen[i] << " lines";
  return ::testing::AssertionSuccess();
}

// Independent of the tangent-line argument: a set fits in a strip of half-width delta iff its
// minimum width is <= 2 delta, and the minimum width is attained in a direction normal to a pair.
bool Coverable(const Points& p, uint32_t mask, double delta) {
  std::vector<Eigen::Vector2d> s;
  for (size_t i = 0; i < p.size(); ++i)
    if ((mask >> i) & 1) s.push_back(p[i]);
  bool distinct = false;
  for (size_t a = 0; a < s.size(); ++a) {
    for (size_t b = a + 1; b < s.size(); ++b) {
      const Eigen::Vector2d d = s[b] - s[a];
      if (d.norm() < 1e-12) continue;
      distinct = true;
      const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()).normalized();
      double lo = INFINITY, hi = -INFINITY;
      for (const auto& q : s) lo = std::min(lo, n.dot(q)), hi = std::max(hi, n.dot(q));
      if (hi - lo <= 2 * delta + 1e-9) return true;
    }
  }
  return !distinct;
}

// The minimum line cover by dynamic programming over all subsets (n <= 12).
int BruteForce(const Points& p, double delta) {
  const int n = static_cast<int>(p.size());
  const uint32_t full = (1u << n) - 1;
  std::vector<char> ok(full + 1);
  for (uint32_t m = 1; m <= full; ++m) ok[m] = Coverable(p, m, delta);
  std::vector<int> best(full + 1, n + 1);
  best[0] = 0;
  for (uint32_t m = 1; m <= full; ++m) {
    const uint32_t low = m & (~m + 1);  // the lowest point must be on some line
    for (uint32_t s = m; s; s = (s - 1) & m)
      if ((s & low) && ok[s]) best[m] = std::min(best[m], 1 + best[m & ~s]);
  }
  return best[full];
}

// Thesis Fig. 4-14: 8 people, N_line 4, 3, 2 -> ord 7.00, 9.33, 14.00.
TEST(LineCoverTest, Fig414FourLinesOrd7) {
  Points p;  // 8 people on a 3 m circle: no 3 of them fit in a 0.6 m strip
  for (int k = 0; k < 8; ++k)
    p.emplace_back(3 * std::cos(k * M_PI / 4), 3 * std::sin(k * M_PI / 4));
  const LineCover c = MinLineCover(p);
  EXPECT_TRUE(c.exact);
  EXPECT_EQ(c.n_lines, 4);
  EXPECT_EQ(BruteForce(p, 0.3), 4);
  EXPECT_TRUE(ValidCover(p, c, 0.3));
  EXPECT_DOUBLE_EQ(Orderliness(p), 7.0);
}

TEST(LineCoverTest, Fig414ThreeLinesOrd9_33) {
  // Two rows of 3 (different headings) and a pair: no 4 people share a strip, so 2 lines fail.
  const Points p = {{0, 0},     {1.2, 0},   {2.4, 0}, {0.3, 3},
                    {1.3, 3.8}, {2.3, 4.6}, {5, 1.5}, {5.6, 2.7}};
  const LineCover c = MinLineCover(p);
  EXPECT_TRUE(c.exact);
  EXPECT_EQ(c.n_lines, 3);
  EXPECT_EQ(BruteForce(p, 0.3), 3);
  EXPECT_TRUE(ValidCover(p, c, 0.3));
  EXPECT_NEAR(Orderliness(p), 28.0 / 3, 1e-12);
  EXPECT_NEAR(Orderliness(p), 9.33, 0.005);
}

TEST(LineCoverTest, Fig414TwoLinesOrd14) {
  const Points p = {{0, 0},   {1, 0.1},   {2, -0.1}, {3, 0},
                    {0.5, 2}, {1.5, 2.2}, {2.5, 2},  {3.5, 1.9}};
  const LineCover c = MinLineCover(p);
  EXPECT_TRUE(c.exact);
  EXPECT_EQ(c.n_lines, 2);
  EXPECT_EQ(BruteForce(p, 0.3), 2);
  EXPECT_TRUE(ValidCover(p, c, 0.3));
  EXPECT_EQ(c.lines[0].size(), 4u);
  EXPECT_DOUBLE_EQ(Orderliness(p), 14.0);
}

TEST(LineCoverTest, MatchesBruteForceOnRandomSmallConfigurations) {
  Rng rng(20240611);
  int checked = 0, multi = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + static_cast<int>(rng.Next() % 9);
    const double side = 1.0 + 3.0 * rng.Uniform01();
    const double delta = trial % 5 == 0 ? 0.0 : 0.05 + 0.4 * rng.Uniform01();
    Points p = Random(n, side, rng.Next());
    if (trial % 7 == 0 && n >= 2) p[1] = p[0];  // coincident people
    LineCoverOptions o;
    o.tolerance_m = delta;
    const LineCover c = MinLineCover(p, o);
    ASSERT_TRUE(c.exact);
    ASSERT_TRUE(ValidCover(p, c, delta)) << "trial " << trial;
    ASSERT_EQ(c.n_lines, BruteForce(p, delta)) << "trial " << trial << " n " << n;
    ++checked;
    multi += c.n_lines >= 3;
  }
  EXPECT_EQ(checked, 400);
  EXPECT_GT(multi, 50);  // the configurations are not all trivial
}

TEST(LineCoverTest, OptimalStripThroughNoTwoPoints) {
  // A zig-zag alternately 0.9 delta above and below y = 0: one strip covers everybody, yet no
  // line through two of them covers everybody.
  const double delta = 0.3;
  Points p;
  for (int k = 0; k < 8; ++k) p.emplace_back(0.5 * k, (k % 2 ? -0.9 : 0.9) * delta);
  for (size_t a = 0; a < p.size(); ++a) {
    for (size_t b = a + 1; b < p.size(); ++b) {
      const Line through{p[a], (p[b] - p[a]).normalized()};
      double worst = 0;
      for (const auto& q : p) worst = std::max(worst, DistanceToLine(through, q));
      ASSERT_GT(worst, delta) << a << " " << b;
    }
  }
  const LineCover c = MinLineCover(p);
  EXPECT_TRUE(c.exact);
  EXPECT_EQ(c.n_lines, 1);
  EXPECT_TRUE(ValidCover(p, c, delta));
}

TEST(LineCoverTest, EmptySingleAndCoincident) {
  const LineCover empty = MinLineCover(Points{});
  EXPECT_EQ(empty.n_lines, 0);
  EXPECT_TRUE(empty.lines.empty());
  EXPECT_EQ(Orderliness(Points{}), 0.0);

  const Points one = {{2, 3}};
  const LineCover c1 = MinLineCover(one);
  EXPECT_EQ(c1.n_lines, 1);
  EXPECT_TRUE(ValidCover(one, c1, 0.3));
  EXPECT_EQ(Orderliness(one), 0.0);

  const Points same(5, Eigen::Vector2d(1, 1));
  LineCoverOptions o;
  o.tolerance_m = 0;
  const LineCover c5 = MinLineCover(same, o);
  EXPECT_EQ(c5.n_lines, 1);
  EXPECT_TRUE(ValidCover(same, c5, 0));

  // Two stacks of coincident people far apart and a third one off their line, delta 0.
  const Points stacks = {{0, 0}, {0, 0}, {4, 1}, {4, 1}, {4, 1}, {2, 3}};
  const LineCover cs = MinLineCover(stacks, o);
  EXPECT_EQ(cs.n_lines, 2);
  EXPECT_TRUE(ValidCover(stacks, cs, 0));
}

TEST(LineCoverTest, FarFromOriginSameAnswer) {
  const Points p = Random(12, 5, 7);
  Points far = p;
  for (auto& q : far) q += Eigen::Vector2d(1e5, -3e5);
  const LineCover a = MinLineCover(p), b = MinLineCover(far);
  EXPECT_EQ(a.n_lines, b.n_lines);
  EXPECT_TRUE(ValidCover(far, b, 0.3));
}

TEST(LineCoverTest, CandidateLinesAreCommonTangents) {
  const double delta = 0.3;
  const Points apart = {{0, 0}, {2, 1}};
  const std::vector<Line> four = CandidateLines(apart, delta);
  ASSERT_EQ(four.size(), 4u);  // 2 outer + 2 inner tangents
  for (const auto& l : four) {
    EXPECT_NEAR(DistanceToLine(l, apart[0]), delta, 1e-12);
    EXPECT_NEAR(DistanceToLine(l, apart[1]), delta, 1e-12);
  }
  const Points close = {{0, 0}, {0.4, 0}};  // closer than 2 delta: no inner tangent
  EXPECT_EQ(CandidateLines(close, delta).size(), 2u);
  EXPECT_EQ(CandidateLines(Points{{1, 1}}, delta).size(), 1u);
}

double Ms(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

TEST(LineCoverTest, ExactFor16And24RandomPeople) {
  for (const int n : {16, 24, 32}) {
    double worst_ms = 0;
    long worst_nodes = 0;
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      const Points p = Random(n, 6, 1000 * n + seed);
      const auto t0 = std::chrono::steady_clock::now();
      const LineCover c = MinLineCover(p);
      worst_ms = std::max(worst_ms, Ms(std::chrono::steady_clock::now() - t0));
      worst_nodes = std::max(worst_nodes, c.nodes);
      EXPECT_TRUE(c.exact) << n << " people, seed " << seed;
      EXPECT_TRUE(ValidCover(p, c, 0.3));
      EXPECT_GE(c.n_lines, 2);
      EXPECT_LE(c.n_lines, (n + 1) / 2);  // pairs always share a line
    }
    std::printf("  %d random people: worst %.2f ms, worst %ld nodes\n", n, worst_ms, worst_nodes);
  }
}

TEST(LineCoverTest, ExactOnStructuredLayouts) {
  Rng rng(99);
  auto jitter = [&] { return 0.1 * (rng.Uniform01() - 0.5); };
  Points rows, circle, clusters;
  for (int r = 0; r < 4; ++r)  // 4 rows of 8, 1 m apart: 4 lines
    for (int k = 0; k < 8; ++k) rows.emplace_back(0.7 * k + jitter(), 1.0 * r + jitter());
  for (int k = 0; k < 24; ++k)  // a 4 m circle, adjacent triples are not aligned
    circle.emplace_back(4 * std::cos(k * M_PI / 12) + jitter(), 4 * std::sin(k * M_PI / 12));
  for (int g = 0; g < 5; ++g) {  // 5 tight clusters of 6
    const Eigen::Vector2d c(6 * rng.Uniform01(), 6 * rng.Uniform01());
    for (int k = 0; k < 6; ++k) clusters.push_back(c + Eigen::Vector2d(jitter(), jitter()) * 2);
  }
  for (const Points* p : {&rows, &circle, &clusters}) {
    const auto t0 = std::chrono::steady_clock::now();
    const LineCover c = MinLineCover(*p);
    const double ms = Ms(std::chrono::steady_clock::now() - t0);
    EXPECT_TRUE(c.exact);
    EXPECT_TRUE(ValidCover(*p, c, 0.3));
    std::printf("  structured %zu people: %d lines, %.2f ms, %ld nodes\n", p->size(), c.n_lines, ms,
                c.nodes);
  }
  EXPECT_EQ(MinLineCover(rows).n_lines, 4);
  EXPECT_LE(MinLineCover(clusters).n_lines, 5);  // a line through two clusters covers both
}

TEST(LineCoverTest, NodeLimitGivesValidGreedyCover) {
  const Points p = Random(24, 6, 5);
  LineCoverOptions o;
  o.node_limit = 1;
  const LineCover limited = MinLineCover(p, o);
  const LineCover full = MinLineCover(p);
  EXPECT_FALSE(limited.exact);
  EXPECT_TRUE(full.exact);
  EXPECT_TRUE(ValidCover(p, limited, 0.3));
  EXPECT_GE(limited.n_lines, full.n_lines);
}

TEST(LineCoverTest, FallbackForHundredsOfPeople) {
  for (const int n : {500, 2000}) {
    const Points p = Random(n, n == 500 ? 20 : 40, n);
    const auto t0 = std::chrono::steady_clock::now();
    const LineCover c = MinLineCover(p);
    const double ms = Ms(std::chrono::steady_clock::now() - t0);
    EXPECT_FALSE(c.exact);
    EXPECT_TRUE(ValidCover(p, c, 0.3));
    EXPECT_LT(c.n_lines, n / 2);
    std::printf("  %d people (greedy): %d lines, %.1f ms\n", n, c.n_lines, ms);
  }
  // Beyond exact_max_people with all pairs.
  const Points p = Random(100, 6, 3);
  const LineCover c = MinLineCover(p);
  EXPECT_FALSE(c.exact);
  EXPECT_TRUE(ValidCover(p, c, 0.3));
}

TEST(LineCoverTest, GreedyPathOnSmallInputsIsValid) {
  LineCoverOptions all_pairs, neighbours;
  all_pairs.exact_max_people = 0;
  neighbours.exact_max_people = 0;
  neighbours.greedy_all_pairs_max_people = 0;
  neighbours.greedy_neighbours = 2;
  for (const int n : {1, 2, 3, 9, 30}) {
    Points p = Random(n, 4, 40 + n);
    if (n >= 3) p[2] = p[0];
    for (const auto* o : {&all_pairs, &neighbours}) {
      const LineCover c = MinLineCover(p, *o);
      EXPECT_FALSE(c.exact);
      EXPECT_TRUE(ValidCover(p, c, 0.3)) << n;
      if (n <= 9) {
        EXPECT_GE(c.n_lines, BruteForce(p, 0.3));
      }
    }
  }
  // Two rows of 4: the greedy finds them too.
  const Points rows = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {0, 2}, {1, 2}, {2, 2}, {3, 2}};
  EXPECT_EQ(MinLineCover(rows, all_pairs).n_lines, 2);
}

TEST(LineCoverTest, BadInput) {
  using hsm::testing::ThrowsWith;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Points bad = {{0, 0}, {1, nan}};
  EXPECT_TRUE(ThrowsWith<DataError>([&] { MinLineCover(bad); }, {"point 1", "not finite"}));
  LineCoverOptions o;
  o.tolerance_m = -0.1;
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] {
        MinLineCover(Points{{0, 0}}, o);
      },
      {"tolerance_m", "-0.1"}));
  o.tolerance_m = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"tolerance_m", "inf"}));
  o = {};
  o.exact_max_people = 65;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"exact_max_people", "65"}));
  o = {};
  o.node_limit = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"node_limit"}));
  EXPECT_TRUE(ThrowsWith<DataError>([] { Orderliness(8, 0); }, {"n_lines", "0"}));
  EXPECT_TRUE(ThrowsWith<DataError>([] { Orderliness(8, 9); }, {"n_lines", "9"}));
  EXPECT_TRUE(ThrowsWith<DataError>([] { Orderliness(-1, 1); }, {"n_people", "-1"}));
}

TEST(LineCoverTest, OrderlinessFormula) {
  EXPECT_EQ(Orderliness(0, 0), 0.0);
  EXPECT_EQ(Orderliness(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(Orderliness(8, 4), 7.0);
  EXPECT_DOUBLE_EQ(Orderliness(8, 3), 28.0 / 3);
  EXPECT_DOUBLE_EQ(Orderliness(8, 2), 14.0);
  EXPECT_DOUBLE_EQ(Orderliness(8, 1), 28.0);
}

}  // namespace
}  // namespace hsm::geometry
