#include "hsm/eval/object_eval.h"

#include <algorithm>
#include <map>

#include "hsm/core/error.h"

namespace hsm::eval {

double ObjectScore::F1() const {
  const double p = Precision(), r = Recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0;
}

ObjectScore& ObjectScore::operator+=(const ObjectScore& o) {
  proposals += o.proposals, objects += o.objects, matched += o.matched;
  over += o.over, under += o.under;
  return *this;
}

Json ObjectScore::ToJson() const {
  return {{"proposals", proposals},   {"objects", objects},      {"matched", matched},
          {"precision", Precision()}, {"recall", Recall()},      {"f1", F1()},
          {"over_segmented", over},   {"under_segmented", under}};
}

std::vector<int> MosdObjects(const std::vector<uint32_t>& labels) {
  std::vector<int> out(labels.size(), -1);
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i] >= 20) out[i] = static_cast<int>(labels[i] / 10) - 2;
  return out;
}

double MosdTableIoU(const std::vector<int>& inliers, const std::vector<uint32_t>& labels) {
  std::vector<char> mine(labels.size(), 0);
  for (int i : inliers) mine[static_cast<size_t>(i)] = 1;
  long inter = 0, uni = 0, truth = 0;
  for (size_t i = 0; i < labels.size(); ++i) {
    const bool t = labels[i] >= 1 && labels[i] <= 9;
    truth += t;
    inter += t && mine[i];
    uni += t || mine[i];
  }
  HSM_CHECK(truth > 0, DataError, "no point has a table label (1-9)");
  return static_cast<double>(inter) / static_cast<double>(uni);
}

ObjectScore ScoreProposals(const std::vector<perception::ObjectProposal>& proposals,
                           const std::vector<int>& truth) {
  std::map<int, long> object_size;
  for (int t : truth)
    if (t >= 0) ++object_size[t];
  ObjectScore s;
  s.proposals = static_cast<long>(proposals.size());
  s.objects = static_cast<long>(object_size.size());
  std::map<int, bool> object_matched;
  std::map<int, int> mostly_inside;  // object -> proposals lying mostly inside it
  for (const auto& p : proposals) {
    std::map<int, long> overlap;
    for (int i : p.points)
      if (truth[static_cast<size_t>(i)] >= 0) ++overlap[truth[static_cast<size_t>(i)]];
    bool matched = false;
    int half_covered = 0;
    for (const auto& [obj, inter] : overlap) {
      const long uni = static_cast<long>(p.points.size()) + object_size[obj] - inter;
      if (2 * inter > uni) matched = true, object_matched[obj] = true;
      if (5 * inter >= 4 * static_cast<long>(p.points.size())) ++mostly_inside[obj];
      if (2 * inter >= object_size[obj]) ++half_covered;
    }
    s.matched += matched;
    if (!matched && half_covered >= 2) ++s.under;
  }
  for (const auto& [obj, size] : object_size)
    if (!object_matched[obj] && mostly_inside[obj] >= 2) ++s.over;
  return s;
}

}  // namespace hsm::eval
