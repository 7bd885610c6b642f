#pragma once
// The one dense matrix type of hsm::learn: row-major doubles, one sample per row. Plain data, so
// copies, comparisons and JSON are obvious; algorithms take rows as std::span.
#include <cstddef>
#include <initializer_list>
#include <span>
#include <vector>

namespace hsm::learn {

struct Matrix {
  int rows = 0;
  int cols = 0;
  std::vector<double> data;  // rows * cols values, row after row

  Matrix() = default;
  Matrix(int rows, int cols, double fill = 0.0);
  // From nested lists, e.g. Matrix::FromRows({{1, 2}, {3, 4}}); DataError on ragged rows.
  static Matrix FromRows(const std::vector<std::vector<double>>& rows);

  double* row(int i) { return data.data() + static_cast<size_t>(i) * cols; }
  const double* row(int i) const { return data.data() + static_cast<size_t>(i) * cols; }
  std::span<double> Row(int i) { return {row(i), static_cast<size_t>(cols)}; }
  std::span<const double> Row(int i) const { return {row(i), static_cast<size_t>(cols)}; }
  double& operator()(int i, int j) { return row(i)[j]; }
  double operator()(int i, int j) const { return row(i)[j]; }
  bool operator==(const Matrix& o) const = default;
};

// The rows `indices` of x, in that order (DataError on an index out of range).
Matrix SelectRows(const Matrix& x, std::span<const int> indices);

// v[indices[0]], v[indices[1]], ... (no range check beyond std::vector::at).
template <typename T>
std::vector<T> SelectItems(std::span<const T> v, std::span<const int> indices) {
  std::vector<T> out;
  out.reserve(indices.size());
  for (int i : indices) out.push_back(v[static_cast<size_t>(i)]);
  return out;
}

}  // namespace hsm::learn
