#pragma once
// Evaluation protocols (folds of sample indices) and the inner-cross-validated SVM grid search.
// Everything is deterministic: the same inputs and seed give the same folds and the same
// selection, whatever the thread count. Index lists are ascending.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/core/json.h"
#include "hsm/learn/matrix.h"
#include "hsm/learn/svm.h"

namespace hsm::learn {

struct Fold {
  std::string name;
  std::vector<int> train, test;  // ascending sample indices, disjoint, together all samples
};

// A uniform integer in [0, n) from rng by rejection sampling (the same on every platform).
uint64_t UniformIndex(Rng& rng, uint64_t n);
// Fisher-Yates shuffle drawing with UniformIndex.
void Shuffle(std::span<int> v, Rng& rng);

// One fold per distinct group (e.g. person id), in ascending group-name order, named after the
// group; its test set is that group's samples. DataError with fewer than 2 distinct groups.
std::vector<Fold> LeaveOneGroupOut(std::span<const std::string> groups);

// `repeats` random splits of n samples ("repeat-1", ...), each holding out a test_fraction share
// (0 < test_fraction < 1): round(test_fraction * n) samples, at least 1 and at most n - 1; with
// y (n labels) stratified, round(test_fraction * n_c) samples of each class c. Repeats draw from
// one Rng(seed) stream. DataError when a split would leave an empty train or test set.
std::vector<Fold> LeaveFramesOut(int n, double test_fraction = 0.2, int repeats = 10,
                                 uint64_t seed = 1, std::span<const int> y = {});

// k folds ("fold-1", ...) that never split a group: the distinct groups, shuffled by Rng(seed),
// are taken largest first (ties in shuffled order) and each goes to the fold with the fewest
// samples so far (ties: the lower fold). k is clamped to the number of groups; DataError with
// fewer than 2 groups or k < 2.
std::vector<Fold> GroupKFold(std::span<const std::string> groups, int k, uint64_t seed);

// k folds stratified by label: each class' samples (classes ascending) are shuffled by one
// Rng(seed) stream and dealt round-robin, continuing from class to class, so fold sizes differ
// by at most one. k is clamped to the number of samples; DataError with fewer than 2 samples or
// k < 2.
std::vector<Fold> StratifiedKFold(std::span<const int> y, int k, uint64_t seed);

// k folds for inner cross-validation: GroupKFold when `groups` holds at least 2 distinct values
// (so validation data are group-held-out), else StratifiedKFold on y. *protocol (if given) is
// set to "group-k-fold" or "stratified-k-fold".
std::vector<Fold> InnerFolds(std::span<const int> y, std::span<const std::string> groups, int k,
                             uint64_t seed, std::string* protocol = nullptr);

struct SvmGrid {
  std::vector<double> c = {0.1, 1, 10, 100};
  std::vector<double> gamma = {0.01, 0.03, 0.1, 0.3, 1};
};

struct SvmGridPoint {
  double c = 0;
  double gamma = 0;
  double mean_accuracy = 0;  // mean over the inner folds of each fold's test accuracy
};

struct SvmSelection {
  double c = 0;
  double gamma = 0;
  double mean_accuracy = 0;
  std::string protocol;             // "group-k-fold" or "stratified-k-fold"
  int folds = 0;                    // inner folds actually used
  std::vector<SvmGridPoint> table;  // every grid point, C ascending, then gamma ascending
  Json ToJson() const;
};

// Grid search over (C, gamma) of an RBF C-SVC (other options from `base`) by inner
// cross-validation: GroupKFold(groups, inner_folds, seed) when groups has at least 2 distinct
// values, else StratifiedKFold(y, inner_folds, seed). The best point has the highest mean
// accuracy; ties (within 1e-12) go to the smaller C, then the smaller gamma. Grid values are
// sorted and de-duplicated. The (grid point x fold) trainings run on `threads` threads; the
// result does not depend on it. x should already be standardised (no scaling happens here).
SvmSelection SelectSvmParams(const Matrix& x_standardized, std::span<const int> y,
                             std::span<const std::string> groups, const SvmGrid& grid,
                             int inner_folds, uint64_t seed, int threads,
                             const SvmOptions& base = {});

}  // namespace hsm::learn
