// Object proposals against labelled objects (eval/object_eval.h).
#include "hsm/eval/object_eval.h"

#include <gtest/gtest.h>

namespace hsm::eval {
namespace object_eval_test {

perception::ObjectProposal Proposal(int from, int to) {  // points [from, to)
  perception::ObjectProposal p;
  for (int i = from; i < to; ++i) p.points.push_back(i);
  return p;
}

TEST(ObjectEval, MatchesOneToOneAtHalfIoUAndCountsBothFailures) {
  // Objects 0: points 0-99, 1: 100-199, 2: 200-299, 3: 300-399.
  std::vector<int> truth(500, -1);
  for (int i = 0; i < 400; ++i) truth[i] = i / 100;
  const std::vector<perception::ObjectProposal> proposals = {
      Proposal(0, 90),     // object 0, IoU 0.9: matched
      Proposal(100, 250),  // half of 2 and all of 1: IoU 100/150 with 1, matched
      Proposal(300, 345),  // object 3 in two pieces, neither above IoU 0.5: over-segmented
      Proposal(345, 390), Proposal(450, 500),  // nothing: a false proposal
  };
  const ObjectScore s = ScoreProposals(proposals, truth);
  EXPECT_EQ(s.proposals, 5);
  EXPECT_EQ(s.objects, 4);
  EXPECT_EQ(s.matched, 2);
  EXPECT_EQ(s.over, 1);
  EXPECT_EQ(s.under, 0);
  EXPECT_DOUBLE_EQ(s.Precision(), 0.4);
  EXPECT_DOUBLE_EQ(s.Recall(), 0.5);
  EXPECT_NEAR(s.F1(), 2 * 0.4 * 0.5 / 0.9, 1e-12);
  // One proposal over two whole objects: under-segmented, neither matched.
  const ObjectScore u = ScoreProposals({Proposal(0, 200)}, truth);
  EXPECT_EQ(u.matched, 0);
  EXPECT_EQ(u.under, 1);
  ObjectScore sum = s;
  sum += u;
  EXPECT_EQ(sum.proposals, 6);
  EXPECT_EQ(sum.ToJson()["under_segmented"], 1);
}

TEST(ObjectEval, MosdLabelsNameTheObjectsOfTheirParts) {
  EXPECT_EQ(MosdObjects({0, 1, 9, 20, 21, 30, 47}), (std::vector<int>{-1, -1, -1, 0, 0, 1, 2}));
}

}  // namespace object_eval_test
}  // namespace hsm::eval
