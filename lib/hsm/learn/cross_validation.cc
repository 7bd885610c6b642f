#include "hsm/learn/cross_validation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "hsm/core/error.h"
#include "hsm/learn/parallel.h"

namespace hsm::learn {
namespace {

// Fold with the given test mask: train = the complement, both ascending.
Fold MakeFold(std::string name, const std::vector<char>& is_test) {
  Fold f;
  f.name = std::move(name);
  for (int i = 0; i < static_cast<int>(is_test.size()); ++i)
    (is_test[i] ? f.test : f.train).push_back(i);
  return f;
}

// Distinct groups in ascending order and each sample's group index.
std::vector<std::string> DistinctGroups(std::span<const std::string> groups,
                                        std::vector<int>* index) {
  std::vector<std::string> names(groups.begin(), groups.end());
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  index->resize(groups.size());
  for (size_t i = 0; i < groups.size(); ++i)
    (*index)[i] =
        static_cast<int>(std::lower_bound(names.begin(), names.end(), groups[i]) - names.begin());
  return names;
}

// Sample indices per distinct label, labels ascending.
std::vector<std::vector<int>> ByClass(std::span<const int> y) {
  std::map<int, std::vector<int>> m;
  for (int i = 0; i < static_cast<int>(y.size()); ++i) m[y[i]].push_back(i);
  std::vector<std::vector<int>> out;
  for (auto& kv : m) out.push_back(std::move(kv.second));
  return out;
}

std::vector<double> SortedUnique(std::vector<double> v, const char* what) {
  HSM_CHECK(!v.empty(), ConfigError, "svm grid: no ", what, " values");
  for (double x : v)
    HSM_CHECK(std::isfinite(x) && x > 0, ConfigError, "svm grid: ", what, " values must be > 0");
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

uint64_t UniformIndex(Rng& rng, uint64_t n) {
  HSM_CHECK(n >= 1, DataError, "UniformIndex needs n >= 1");
  const uint64_t max = std::numeric_limits<uint64_t>::max();
  const uint64_t limit = max - (max % n + 1) % n;  // draws above it would bias the modulo
  for (;;) {
    const uint64_t r = rng.Next();
    if (r <= limit) return r % n;
  }
}

void Shuffle(std::span<int> v, Rng& rng) {
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[UniformIndex(rng, i)]);
}

std::vector<Fold> LeaveOneGroupOut(std::span<const std::string> groups) {
  std::vector<int> gi;
  const std::vector<std::string> names = DistinctGroups(groups, &gi);
  HSM_CHECK(names.size() >= 2, DataError, "leave-one-group-out needs at least 2 groups, got ",
            names.size());
  std::vector<Fold> folds;
  for (int g = 0; g < static_cast<int>(names.size()); ++g) {
    std::vector<char> is_test(groups.size());
    for (size_t i = 0; i < groups.size(); ++i) is_test[i] = gi[i] == g;
    folds.push_back(MakeFold(names[g], is_test));
  }
  return folds;
}

std::vector<Fold> LeaveFramesOut(int n, double test_fraction, int repeats, uint64_t seed,
                                 std::span<const int> y) {
  HSM_CHECK(n >= 2, DataError, "leave-frames-out needs at least 2 samples, got ", n);
  HSM_CHECK(test_fraction > 0 && test_fraction < 1, ConfigError,
            "leave-frames-out: test_fraction must be in (0, 1), got ", test_fraction);
  HSM_CHECK(repeats >= 1, ConfigError, "leave-frames-out: repeats must be >= 1, got ", repeats);
  HSM_CHECK(y.empty() || static_cast<int>(y.size()) == n, DataError, "leave-frames-out: ", y.size(),
            " labels for ", n, " samples");
  std::vector<std::vector<int>> strata;
  if (y.empty()) {
    strata.emplace_back(n);
    std::iota(strata[0].begin(), strata[0].end(), 0);
  } else {
    strata = ByClass(y);
  }
  std::vector<int> n_test(strata.size());
  int total = 0;
  for (size_t s = 0; s < strata.size(); ++s) {
    const int size = static_cast<int>(strata[s].size());
    n_test[s] = static_cast<int>(std::llround(test_fraction * size));
    if (y.empty()) n_test[s] = std::clamp(n_test[s], 1, n - 1);
    total += n_test[s];
  }
  HSM_CHECK(total >= 1 && total <= n - 1, DataError, "leave-frames-out: holding out ",
            test_fraction, " of ", n, " samples leaves an empty train or test set");
  Rng rng(seed);
  std::vector<Fold> folds;
  for (int r = 0; r < repeats; ++r) {
    std::vector<char> is_test(n, 0);
    for (size_t s = 0; s < strata.size(); ++s) {
      std::vector<int> idx = strata[s];
      Shuffle(idx, rng);
      for (int t = 0; t < n_test[s]; ++t) is_test[idx[t]] = 1;
    }
    folds.push_back(MakeFold("repeat-" + std::to_string(r + 1), is_test));
  }
  return folds;
}

std::vector<Fold> GroupKFold(std::span<const std::string> groups, int k, uint64_t seed) {
  std::vector<int> gi;
  const std::vector<std::string> names = DistinctGroups(groups, &gi);
  const int n_groups = static_cast<int>(names.size());
  HSM_CHECK(n_groups >= 2, DataError, "group k-fold needs at least 2 groups, got ", n_groups);
  HSM_CHECK(k >= 2, ConfigError, "group k-fold needs k >= 2, got ", k);
  k = std::min(k, n_groups);
  std::vector<int> size(n_groups, 0);
  for (int g : gi) ++size[g];
  std::vector<int> order(n_groups);
  std::iota(order.begin(), order.end(), 0);
  Rng rng(seed);
  Shuffle(order, rng);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return size[a] > size[b]; });
  std::vector<int> fold_of(n_groups), fold_size(k, 0);
  for (int g : order) {
    const int f =
        static_cast<int>(std::min_element(fold_size.begin(), fold_size.end()) - fold_size.begin());
    fold_of[g] = f;
    fold_size[f] += size[g];
  }
  std::vector<Fold> folds;
  for (int f = 0; f < k; ++f) {
    std::vector<char> is_test(groups.size());
    for (size_t i = 0; i < groups.size(); ++i) is_test[i] = fold_of[gi[i]] == f;
    folds.push_back(MakeFold("fold-" + std::to_string(f + 1), is_test));
  }
  return folds;
}

std::vector<Fold> StratifiedKFold(std::span<const int> y, int k, uint64_t seed) {
  const int n = static_cast<int>(y.size());
  HSM_CHECK(n >= 2, DataError, "stratified k-fold needs at least 2 samples, got ", n);
  HSM_CHECK(k >= 2, ConfigError, "stratified k-fold needs k >= 2, got ", k);
  k = std::min(k, n);
  std::vector<int> fold_of(n);
  Rng rng(seed);
  int pos = 0;
  for (std::vector<int>& idx : ByClass(y)) {
    Shuffle(idx, rng);
    for (int i : idx) fold_of[i] = pos++ % k;
  }
  std::vector<Fold> folds;
  for (int f = 0; f < k; ++f) {
    std::vector<char> is_test(n);
    for (int i = 0; i < n; ++i) is_test[i] = fold_of[i] == f;
    folds.push_back(MakeFold("fold-" + std::to_string(f + 1), is_test));
  }
  return folds;
}

Json SvmSelection::ToJson() const {
  Json t = Json::array();
  for (const auto& p : table)
    t.push_back({{"c", p.c}, {"gamma", p.gamma}, {"mean_accuracy", p.mean_accuracy}});
  return Json{
      {"c", c},         {"gamma", gamma}, {"mean_accuracy", mean_accuracy}, {"protocol", protocol},
      {"folds", folds}, {"table", t}};
}

std::vector<Fold> InnerFolds(std::span<const int> y, std::span<const std::string> groups, int k,
                             uint64_t seed, std::string* protocol) {
  std::vector<int> gi;
  const bool grouped = !groups.empty() && DistinctGroups(groups, &gi).size() >= 2;
  if (protocol) *protocol = grouped ? "group-k-fold" : "stratified-k-fold";
  return grouped ? GroupKFold(groups, k, seed) : StratifiedKFold(y, k, seed);
}

SvmSelection SelectSvmParams(const Matrix& x, std::span<const int> y,
                             std::span<const std::string> groups, const SvmGrid& grid,
                             int inner_folds, uint64_t seed, int threads, const SvmOptions& base) {
  HSM_CHECK(static_cast<size_t>(x.rows) == y.size(), DataError, "svm grid search: ", x.rows,
            " rows but ", y.size(), " labels");
  HSM_CHECK(groups.empty() || groups.size() == y.size(), DataError,
            "svm grid search: ", groups.size(), " groups for ", y.size(), " samples");
  HSM_CHECK(inner_folds >= 2, ConfigError, "svm grid search: inner_folds must be >= 2, got ",
            inner_folds);
  base.Check();
  const std::vector<double> cs = SortedUnique(grid.c, "C");
  const std::vector<double> gammas = SortedUnique(grid.gamma, "gamma");

  SvmSelection sel;
  const std::vector<Fold> folds = InnerFolds(y, groups, inner_folds, seed, &sel.protocol);
  const int n_folds = static_cast<int>(folds.size());
  sel.folds = n_folds;
  std::vector<Matrix> train_x(n_folds);
  std::vector<std::vector<int>> train_y(n_folds);
  for (int f = 0; f < n_folds; ++f) {
    train_x[f] = SelectRows(x, folds[f].train);
    train_y[f] = SelectItems(y, folds[f].train);
  }

  const int n_points = static_cast<int>(cs.size() * gammas.size());
  std::vector<double> accuracy(static_cast<size_t>(n_points) * n_folds, 0.0);
  ParallelFor(n_points * n_folds, threads, [&](int job) {
    const int point = job / n_folds, f = job % n_folds;
    SvmOptions o = base;
    o.c = cs[point / gammas.size()];
    o.gamma = gammas[point % gammas.size()];
    const SvmModel model = SvmModel::Train(train_x[f], train_y[f], o);
    int correct = 0;
    for (int i : folds[f].test) correct += model.Predict(x.Row(i)) == y[i];
    accuracy[job] = static_cast<double>(correct) / static_cast<double>(folds[f].test.size());
  });

  for (int point = 0; point < n_points; ++point) {
    double sum = 0;
    for (int f = 0; f < n_folds; ++f) sum += accuracy[static_cast<size_t>(point) * n_folds + f];
    SvmGridPoint p{cs[point / gammas.size()], gammas[point % gammas.size()], sum / n_folds};
    if (sel.table.empty() || p.mean_accuracy > sel.mean_accuracy + 1e-12) {
      sel.c = p.c;
      sel.gamma = p.gamma;
      sel.mean_accuracy = p.mean_accuracy;
    }
    sel.table.push_back(p);
  }
  return sel;
}

}  // namespace hsm::learn
