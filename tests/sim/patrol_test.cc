// The patrol tour and its legs (patrol.h) on a hand-built graph.
#include "hsm/sim/patrol.h"

#include <gtest/gtest.h>

#include "sim/sim_test_util.h"

namespace hsm::sim {
namespace {

// start, P0..P3 on travel times: P0 and P2 near the start, P1 near P0, P3 near P2.
PlanningGraph TreeGraph() {
  PlanningGraph g;
  g.nodes = {"start", "P0", "P1", "P2", "P3"};
  g.first_psl = 1;
  g.num_psls = 4;
  g.travel_s = {{0, 10, 30, 12, 40},
                {10, 0, 5, 20, 50},
                {30, 5, 0, 35, 60},
                {12, 20, 35, 0, 8},
                {40, 50, 60, 8, 0}};
  return g;
}

TEST(Patrol, TourIsThePreorderOfTheNearestNeighbourTree) {
  // Prim from start: P0 (10), P1 via P0 (5), P2 (12), P3 via P2 (8); children nearest first.
  EXPECT_EQ(PatrolTour(TreeGraph()), (std::vector<int>{1, 2, 3, 4}));
  PlanningGraph g = TreeGraph();
  g.travel_s[0][3] = g.travel_s[3][0] = 9;  // P2 now nearer the start than P0
  EXPECT_EQ(PatrolTour(g), (std::vector<int>{3, 4, 1, 2}));
}

TEST(Patrol, LegsGoToTheNextPslAndDwellThere) {
  const PlanningGraph g = TreeGraph();
  Patrol p({1, 3});
  auto leg = p.NextLeg(g, 0, 20);
  ASSERT_EQ(leg.size(), 2u);
  EXPECT_EQ(leg[0].action, "go_to");
  EXPECT_EQ(leg[0].node, 1);
  EXPECT_EQ(leg[0].duration_s, 10);
  EXPECT_EQ(leg[1].action, "observe");
  EXPECT_EQ(leg[1].node, 1);
  EXPECT_EQ(leg[1].duration_s, 20);
  leg = p.NextLeg(g, 1, 20);
  ASSERT_EQ(leg.size(), 2u);
  EXPECT_EQ(leg[0].node, 3);
  EXPECT_EQ(leg[0].duration_s, 20);
  // Round again; already at P0: only the look.
  leg = p.NextLeg(g, 1, 15);
  ASSERT_EQ(leg.size(), 1u);
  EXPECT_EQ(leg[0].action, "observe");
  EXPECT_EQ(leg[0].node, 1);
  EXPECT_EQ(leg[0].duration_s, 15);
  EXPECT_TRUE(Patrol({}).NextLeg(g, 0, 20).empty());
}

}  // namespace
}  // namespace hsm::sim
