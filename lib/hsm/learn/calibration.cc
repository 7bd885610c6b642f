#include "hsm/learn/calibration.h"

#include <algorithm>
#include <cmath>

#include "hsm/core/error.h"

namespace hsm::learn {

Json ReliabilityBin::ToJson() const {
  return {{"lo", lo},
          {"hi", hi},
          {"count", count},
          {"mean_confidence", mean_confidence},
          {"accuracy", accuracy}};
}

Json Reliability::ToJson() const {
  Json b = Json::array();
  for (const auto& bin : bins) b.push_back(bin.ToJson());
  return {{"samples", samples}, {"ece", ece}, {"mce", mce}, {"bins", b}};
}

Reliability TopLabelReliability(const Matrix& probs, std::span<const int> truth, int n_bins) {
  HSM_CHECK(n_bins >= 1, DataError, "reliability: need at least one bin, got ", n_bins);
  HSM_CHECK(static_cast<size_t>(probs.rows) == truth.size(), DataError, "reliability: ", probs.rows,
            " probability rows for ", truth.size(), " labels");
  Reliability r;
  r.bins.resize(n_bins);
  std::vector<double> conf_sum(n_bins, 0.0), correct(n_bins, 0.0);
  for (int b = 0; b < n_bins; ++b) {
    r.bins[b].lo = static_cast<double>(b) / n_bins;
    r.bins[b].hi = static_cast<double>(b + 1) / n_bins;
  }
  for (int i = 0; i < probs.rows; ++i) {
    HSM_CHECK(truth[i] >= 0 && truth[i] < probs.cols, DataError, "reliability: label ", truth[i],
              " of sample ", i, " is outside [0, ", probs.cols, ")");
    const auto row = probs.Row(i);
    const int top = static_cast<int>(std::max_element(row.begin(), row.end()) - row.begin());
    const double conf = row[top];
    const int b = std::clamp(static_cast<int>(std::floor(conf * n_bins)), 0, n_bins - 1);
    ++r.bins[b].count;
    conf_sum[b] += conf;
    if (top == truth[i]) correct[b] += 1;
  }
  r.samples = probs.rows;
  for (int b = 0; b < n_bins; ++b) {
    ReliabilityBin& bin = r.bins[b];
    if (bin.count == 0) continue;
    bin.mean_confidence = conf_sum[b] / static_cast<double>(bin.count);
    bin.accuracy = correct[b] / static_cast<double>(bin.count);
    const double gap = std::abs(bin.accuracy - bin.mean_confidence);
    r.ece += gap * static_cast<double>(bin.count) / static_cast<double>(r.samples);
    r.mce = std::max(r.mce, gap);
  }
  return r;
}

}  // namespace hsm::learn
