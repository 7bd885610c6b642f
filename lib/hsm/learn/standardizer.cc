#include "hsm/learn/standardizer.h"

#include <cmath>
#include <numeric>

#include "hsm/core/error.h"

namespace hsm::learn {

Standardizer Standardizer::Fit(const Matrix& x) {
  std::vector<int> rows(x.rows);
  std::iota(rows.begin(), rows.end(), 0);
  return Fit(x, rows);
}

Standardizer Standardizer::Fit(const Matrix& x, std::span<const int> rows) {
  HSM_CHECK(!rows.empty(), DataError, "standardizer: no rows to fit");
  Standardizer s;
  const int d = x.cols;
  s.mean_.assign(d, 0.0);
  s.std_.assign(d, 0.0);
  std::vector<bool> constant(d, true);
  for (int i : rows) {
    HSM_CHECK(i >= 0 && i < x.rows, DataError, "standardizer: row ", i, " out of range");
    const double* r = x.row(i);
    for (int j = 0; j < d; ++j) {
      HSM_CHECK(std::isfinite(r[j]), DataError, "standardizer: row ", i, " feature ", j,
                " is not finite");
      s.mean_[j] += r[j];
      constant[j] = constant[j] && r[j] == x.row(rows[0])[j];
    }
  }
  const double n = static_cast<double>(rows.size());
  for (int j = 0; j < d; ++j) s.mean_[j] /= n;
  // Two-pass variance: no cancellation for large offsets (millimetres, timestamps).
  for (int i : rows) {
    const double* r = x.row(i);
    for (int j = 0; j < d; ++j) s.std_[j] += (r[j] - s.mean_[j]) * (r[j] - s.mean_[j]);
  }
  for (int j = 0; j < d; ++j) {
    if (constant[j]) {
      s.mean_[j] = x.row(rows[0])[j];
      s.std_[j] = 1.0;
    } else {
      s.std_[j] = std::sqrt(s.std_[j] / n);
    }
  }
  return s;
}

void Standardizer::Transform(std::span<double> row) const {
  HSM_CHECK(static_cast<int>(row.size()) == dim(), DataError, "standardizer: a row has ",
            row.size(), " features, expected ", dim());
  for (int j = 0; j < dim(); ++j) row[j] = (row[j] - mean_[j]) / std_[j];
}

void Standardizer::Transform(Matrix* x) const {
  HSM_CHECK(x->cols == dim(), DataError, "standardizer: the matrix has ", x->cols,
            " features, expected ", dim());
  for (int i = 0; i < x->rows; ++i) Transform(x->Row(i));
}

Matrix Standardizer::Transformed(const Matrix& x) const {
  Matrix out = x;
  Transform(&out);
  return out;
}

Json Standardizer::ToJson() const {
  return Json{{"format", "hsm.standardizer"}, {"version", 1}, {"mean", mean_}, {"std", std_}};
}

Standardizer Standardizer::FromJson(const Json& j) {
  CheckJsonFormat(j, "standardizer", 1, "standardizer");
  Standardizer s;
  try {
    s.mean_ = j.at("mean").get<std::vector<double>>();
    s.std_ = j.at("std").get<std::vector<double>>();
  } catch (const Json::exception& e) {
    throw DataError(std::string("standardizer: bad JSON: ") + e.what());
  }
  HSM_CHECK(s.mean_.size() == s.std_.size(), DataError, "standardizer: ", s.mean_.size(),
            " means but ", s.std_.size(), " standard deviations");
  for (size_t j = 0; j < s.std_.size(); ++j)
    HSM_CHECK(std::isfinite(s.mean_[j]) && std::isfinite(s.std_[j]) && s.std_[j] > 0, DataError,
              "standardizer: feature ", j, " has a non-finite mean or a std that is not > 0");
  return s;
}

}  // namespace hsm::learn
