#include "hsm/learn/matrix.h"

#include <algorithm>

#include "hsm/core/error.h"

namespace hsm::learn {

Matrix::Matrix(int r, int c, double fill) : rows(r), cols(c) {
  HSM_CHECK(r >= 0 && c >= 0, DataError, "matrix size ", r, " x ", c, " is negative");
  data.assign(static_cast<size_t>(r) * static_cast<size_t>(c), fill);
}

Matrix Matrix::FromRows(const std::vector<std::vector<double>>& rows) {
  Matrix m(static_cast<int>(rows.size()), rows.empty() ? 0 : static_cast<int>(rows[0].size()));
  for (int i = 0; i < m.rows; ++i) {
    HSM_CHECK(static_cast<int>(rows[i].size()) == m.cols, DataError, "matrix row ", i, " has ",
              rows[i].size(), " values, row 0 has ", m.cols);
    std::copy(rows[i].begin(), rows[i].end(), m.row(i));
  }
  return m;
}

Matrix SelectRows(const Matrix& x, std::span<const int> indices) {
  Matrix out(static_cast<int>(indices.size()), x.cols);
  for (size_t k = 0; k < indices.size(); ++k) {
    const int i = indices[k];
    HSM_CHECK(i >= 0 && i < x.rows, DataError, "row index ", i, " out of range [0, ", x.rows, ")");
    std::copy(x.row(i), x.row(i) + x.cols, out.row(static_cast<int>(k)));
  }
  return out;
}

}  // namespace hsm::learn
