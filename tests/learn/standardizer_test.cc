#include "hsm/learn/standardizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::learn {
namespace {

using hsm::testing::ThrowsWith;

TEST(Standardizer, HandComputed3x2WithConstantColumn) {
  const Matrix x = Matrix::FromRows({{1, 5}, {2, 5}, {6, 5}});
  const Standardizer s = Standardizer::Fit(x);
  ASSERT_EQ(s.dim(), 2);
  // Column 0: mean 3, population variance (4 + 1 + 9) / 3 = 14/3.
  EXPECT_DOUBLE_EQ(s.mean()[0], 3.0);
  EXPECT_NEAR(s.std()[0], std::sqrt(14.0 / 3.0), 1e-15);
  EXPECT_NEAR(s.std()[0], 2.1602468994692867, 1e-15);
  // Column 1 is constant: mean 5, std 1, transforms to exactly 0.
  EXPECT_EQ(s.mean()[1], 5.0);
  EXPECT_EQ(s.std()[1], 1.0);
  const Matrix z = s.Transformed(x);
  EXPECT_NEAR(z(0, 0), -0.9258200997725514, 1e-15);
  EXPECT_NEAR(z(1, 0), -0.4629100498862757, 1e-15);
  EXPECT_NEAR(z(2, 0), 1.3887301496588271, 1e-15);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(z(i, 1), 0.0);
  // Standardised columns have mean 0 and population std 1.
  EXPECT_NEAR(z(0, 0) + z(1, 0) + z(2, 0), 0.0, 1e-15);
  EXPECT_NEAR((z(0, 0) * z(0, 0) + z(1, 0) * z(1, 0) + z(2, 0) * z(2, 0)) / 3, 1.0, 1e-15);
}

TEST(Standardizer, FitOnRowSubsetAndTransformRow) {
  const Matrix x = Matrix::FromRows({{1, 0}, {100, 100}, {3, 2}});
  const std::vector<int> rows = {0, 2};
  const Standardizer s = Standardizer::Fit(x, rows);
  EXPECT_DOUBLE_EQ(s.mean()[0], 2.0);
  EXPECT_DOUBLE_EQ(s.std()[0], 1.0);
  EXPECT_DOUBLE_EQ(s.mean()[1], 1.0);
  EXPECT_DOUBLE_EQ(s.std()[1], 1.0);
  std::vector<double> r = {100, 100};
  s.Transform(r);
  EXPECT_DOUBLE_EQ(r[0], 98.0);
  EXPECT_DOUBLE_EQ(r[1], 99.0);
}

TEST(Standardizer, JsonRoundTripIsExact) {
  const Matrix x = Matrix::FromRows({{0.1, 1e6}, {0.7, -3e5}, {1.0 / 3, 42}});
  const Standardizer s = Standardizer::Fit(x);
  const Standardizer t = Standardizer::FromJson(Json::parse(s.ToJson().dump()));
  EXPECT_EQ(t.mean(), s.mean());
  EXPECT_EQ(t.std(), s.std());
  EXPECT_EQ(t.ToJson().dump(), s.ToJson().dump());
}

TEST(Standardizer, Errors) {
  EXPECT_TRUE(ThrowsWith<DataError>([] { Standardizer::Fit(Matrix(0, 2)); }, {"no rows"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] {
        Standardizer::Fit(Matrix::FromRows({{1, NAN}}));
      },
      {"row 0 feature 1", "finite"}));
  const Standardizer s = Standardizer::Fit(Matrix::FromRows({{1, 2}, {3, 4}}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        std::vector<double> r(3);
        s.Transform(r);
      },
      {"3 features, expected 2"}));
  Json bad = s.ToJson();
  bad["std"] = {1.0, 0.0};
  EXPECT_TRUE(ThrowsWith<DataError>([&] { Standardizer::FromJson(bad); }, {"feature 1"}));
  bad["format"] = "hsm.svm";
  EXPECT_TRUE(ThrowsWith<DataError>([&] { Standardizer::FromJson(bad); }, {"hsm.standardizer"}));
}

}  // namespace
}  // namespace hsm::learn
