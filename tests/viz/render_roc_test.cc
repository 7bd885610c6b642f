// RenderRocCurves: each curve drawn in its context colour, the sizes checked.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/io/image.h"
#include "hsm/viz/render.h"

namespace hsm::viz {
namespace {

using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;

int CountColour(const cv::Mat& img, const std::array<uint8_t, 3>& rgb) {
  const cv::Vec3b bgr(rgb[2], rgb[1], rgb[0]);
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) n += img.at<cv::Vec3b>(y, x) == bgr;
  return n;
}

TEST(RenderRocCurves, DrawsEachCurveInItsColourAndChecksSizes) {
  TempDir dir;
  const std::string path = dir.File("roc.png");
  const std::vector<std::pair<double, double>> good = {{0, 0}, {0.05, 0.9}, {1, 1}};
  const std::vector<std::pair<double, double>> chance = {{0, 0}, {1, 1}};
  RenderRocCurves({good, chance}, {"context", "swap"}, {0.97, 0.5}, "ROC", path);
  const cv::Mat img = io::ReadPng(path);
  ASSERT_EQ(img.type(), CV_8UC3);
  // Each curve's colour: its line and its legend square.
  EXPECT_GT(CountColour(img, ContextColour(0)), 400);
  EXPECT_GT(CountColour(img, ContextColour(1)), 400);
  EXPECT_EQ(CountColour(img, ContextColour(2)), 0);
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] {
        RenderRocCurves({good}, {"a", "b"}, {0.9}, "ROC", path);
      },
      {"1 curves, 2 names"}));
}

}  // namespace
}  // namespace hsm::viz
