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

namespace {

// The table of bins with their counts, summed confidences and hits.
Reliability Finish(const std::vector<int64_t>& count, const std::vector<double>& conf_sum,
                   const std::vector<double>& hits) {
  const int n_bins = static_cast<int>(count.size());
  Reliability r;
  r.bins.resize(n_bins);
  for (int b = 0; b < n_bins; ++b) {
    ReliabilityBin& bin = r.bins[b];
    bin.lo = static_cast<double>(b) / n_bins;
    bin.hi = static_cast<double>(b + 1) / n_bins;
    bin.count = count[b];
    r.samples += count[b];
  }
  for (int b = 0; b < n_bins; ++b) {
    ReliabilityBin& bin = r.bins[b];
    if (bin.count == 0) continue;
    bin.mean_confidence = conf_sum[b] / static_cast<double>(bin.count);
    bin.accuracy = hits[b] / static_cast<double>(bin.count);
    const double gap = std::abs(bin.accuracy - bin.mean_confidence);
    r.ece += gap * static_cast<double>(bin.count) / static_cast<double>(r.samples);
    r.mce = std::max(r.mce, gap);
  }
  return r;
}

int Bin(double p, int n_bins) {
  return std::clamp(static_cast<int>(std::floor(p * n_bins)), 0, n_bins - 1);
}

}  // namespace

Reliability TopLabelReliability(const Matrix& probs, std::span<const int> truth, int n_bins) {
  HSM_CHECK(n_bins >= 1, DataError, "reliability: need at least one bin, got ", n_bins);
  HSM_CHECK(static_cast<size_t>(probs.rows) == truth.size(), DataError, "reliability: ", probs.rows,
            " probability rows for ", truth.size(), " labels");
  std::vector<int64_t> count(n_bins, 0);
  std::vector<double> conf_sum(n_bins, 0.0), correct(n_bins, 0.0);
  for (int i = 0; i < probs.rows; ++i) {
    HSM_CHECK(truth[i] >= 0 && truth[i] < probs.cols, DataError, "reliability: label ", truth[i],
              " of sample ", i, " is outside [0, ", probs.cols, ")");
    const auto row = probs.Row(i);
    const int top = static_cast<int>(std::max_element(row.begin(), row.end()) - row.begin());
    const double conf = row[top];
    const int b = Bin(conf, n_bins);
    ++count[b];
    conf_sum[b] += conf;
    if (top == truth[i]) correct[b] += 1;
  }
  return Finish(count, conf_sum, correct);
}

BinaryReliability::BinaryReliability(int n_bins) {
  HSM_CHECK(n_bins >= 1, DataError, "reliability: need at least one bin, got ", n_bins);
  count_.assign(n_bins, 0);
  p_sum_.assign(n_bins, 0.0);
  events_.assign(n_bins, 0.0);
}

void BinaryReliability::Add(double p, bool event) {
  HSM_CHECK(std::isfinite(p) && p >= 0 && p <= 1, DataError, "reliability: probability ", p,
            " is outside [0, 1]");
  const int b = Bin(p, static_cast<int>(count_.size()));
  ++count_[b];
  p_sum_[b] += p;
  events_[b] += event;
}

Reliability BinaryReliability::Result() const { return Finish(count_, p_sum_, events_); }

}  // namespace hsm::learn
