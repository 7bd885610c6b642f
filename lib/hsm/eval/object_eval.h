#pragma once
// Object proposals (perception/object_proposals.h) against labelled objects: one-to-one matches
// at point IoU >= 0.5 (an IoU above 0.5 can pair a proposal with one object only), precision,
// recall and F1 over objects, and the two ways of failing.
#include <vector>

#include "hsm/core/json.h"
#include "hsm/perception/object_proposals.h"

namespace hsm::eval {

struct ObjectScore {
  long proposals = 0, objects = 0, matched = 0;
  // Over-segmentation: an unmatched object of which two or more proposals lie mostly (>= 80 % of
  // their points) inside it. Under-segmentation: an unmatched proposal that covers at least half
  // of each of two or more objects.
  long over = 0, under = 0;
  double Precision() const { return proposals ? static_cast<double>(matched) / proposals : 0; }
  double Recall() const { return objects ? static_cast<double>(matched) / objects : 0; }
  double F1() const;
  ObjectScore& operator+=(const ObjectScore& o);
  Json ToJson() const;
};

// truth[i] = the object of point i (>= 0) or -1 (none); one entry per point of the cloud.
ObjectScore ScoreProposals(const std::vector<perception::ObjectProposal>& proposals,
                           const std::vector<int>& truth);

// mOSD's labels (its README): 0 invalid, 1-9 the table's parts, 10 k + j part j of object k
// (k >= 2): the object of each point, label / 10 - 2 for labels >= 20, else -1.
std::vector<int> MosdObjects(const std::vector<uint32_t>& labels);

// Point IoU of a table plane's points (`inliers`, point indices; empty: no table found) against
// the points mOSD labels as the table (1-9). DataError when no point has such a label.
double MosdTableIoU(const std::vector<int>& inliers, const std::vector<uint32_t>& labels);

}  // namespace hsm::eval
