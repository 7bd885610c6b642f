// RenderConfusionMatrix: absent classes are left out, the diagonal of a perfect classifier has the
// full colour, non-ASCII titles are substituted, errors are IoError / ConfigError.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/io/image.h"
#include "hsm/learn/metrics.h"
#include "hsm/viz/render.h"

namespace hsm::viz {
namespace {

using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;

// Pixels exactly of BGR colour `bgr`.
int CountColour(const cv::Mat& img, const cv::Vec3b& bgr) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) n += img.at<cv::Vec3b>(y, x) == bgr;
  return n;
}

cv::Vec3b FullShare() {
  const auto rgb = ContextColour(0);
  return {rgb[2], rgb[1], rgb[0]};
}

cv::Mat Render(const learn::ConfusionMatrix& cm, const std::vector<std::string>& labels,
               const std::string& title, const TempDir& dir, const std::string& name) {
  const std::string path = dir.File(name);
  RenderConfusionMatrix(cm, labels, title, path);
  EXPECT_TRUE(std::filesystem::exists(path));
  cv::Mat img = io::ReadPng(path);
  EXPECT_FALSE(img.empty()) << path << " does not decode";
  return img;
}

TEST(RenderConfusionMatrix, AbsentClassIsLeftOut) {
  TempDir dir;
  // 3 classes, "b" neither in truth nor predicted.
  learn::ConfusionMatrix three(3);
  three.Add(0, 0, 40);
  three.Add(0, 2, 10);
  three.Add(2, 0, 5);
  three.Add(2, 2, 45);
  learn::ConfusionMatrix two(2);
  two.Add(0, 0, 40);
  two.Add(0, 1, 10);
  two.Add(1, 0, 5);
  two.Add(1, 1, 45);
  const cv::Mat a = Render(three, {"a", "b", "c"}, "title", dir, "three.png");
  const cv::Mat b = Render(two, {"a", "c"}, "title", dir, "two.png");
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_L1), 0.0) << "the absent class changed the picture";

  // With "b" present the picture grows.
  three.Add(1, 1, 30);
  const cv::Mat c = Render(three, {"a", "b", "c"}, "title", dir, "three_full.png");
  ASSERT_FALSE(c.empty());
  EXPECT_GT(c.cols, b.cols);
  EXPECT_GT(c.rows, b.rows);
}

TEST(RenderConfusionMatrix, DiagonalOfAPerfectClassifierHasTheFullColour) {
  TempDir dir;
  learn::ConfusionMatrix perfect(3), half(3);
  for (int c = 0; c < 3; ++c) {
    perfect.Add(c, c, 100);
    half.Add(c, c, 50);
    half.Add(c, (c + 1) % 3, 50);
  }
  const cv::Mat p = Render(perfect, {"sit", "stand", "walk"}, "perfect", dir, "perfect.png");
  const cv::Mat h = Render(half, {"sit", "stand", "walk"}, "half", dir, "half.png");
  ASSERT_FALSE(p.empty());
  ASSERT_FALSE(h.empty());
  // Three full-colour cells (at least 64 x 44 each, less their text) against only the top of
  // the colour bar.
  EXPECT_GT(CountColour(p, FullShare()), 3 * 2000);
  EXPECT_LT(CountColour(h, FullShare()), 200);
}

TEST(RenderConfusionMatrix, NonAsciiTitleIsSubstituted) {
  TempDir dir;
  learn::ConfusionMatrix cm(2);
  cm.Add(0, 0, 9);
  cm.Add(1, 0, 1);
  cm.Add(1, 1, 8);
  const cv::Mat u =
      Render(cm, {"standing", "sitting"},
             "KARD LOPO, posture models \u2014 accuracy 0.912 \u00b1 0.051", dir, "utf8.png");
  const cv::Mat a =
      Render(cm, {"standing", "sitting"}, "KARD LOPO, posture models - accuracy 0.912 +/- 0.051",
             dir, "ascii.png");
  ASSERT_FALSE(u.empty());
  ASSERT_EQ(u.size(), a.size());
  EXPECT_EQ(cv::norm(u, a, cv::NORM_L1), 0.0);
}

TEST(RenderConfusionMatrix, LongTitleFits) {
  TempDir dir;
  learn::ConfusionMatrix cm(2);
  cm.Add(0, 0, 3);
  cm.Add(1, 1, 3);
  const std::string long_title(300, 'W');
  const cv::Mat img = Render(cm, {}, long_title, dir, "long.png");
  ASSERT_FALSE(img.empty());
  // Hershey SIMPLEX at the smallest title size (0.4) draws 'W' about 10 px wide.
  EXPECT_GT(img.cols, 300 * 8);
}

TEST(RenderConfusionMatrix, EmptyMatrixStillRenders) {
  TempDir dir;
  const cv::Mat img = Render(learn::ConfusionMatrix(4), {}, "nothing", dir, "empty.png");
  EXPECT_FALSE(img.empty());
}

TEST(RenderConfusionMatrix, Errors) {
  TempDir dir;
  learn::ConfusionMatrix cm(2);
  cm.Add(0, 0);
  EXPECT_TRUE(ThrowsWith<IoError>(
      [&] {
        RenderConfusionMatrix(cm, {"a", "b"}, "t", dir.File("no/such/dir/cm.png"));
      },
      {}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] {
        RenderConfusionMatrix(cm, {"a", "b", "c"}, "t", dir.File("cm.png"));
      },
      {"3 labels for 2 classes"}));
}

}  // namespace
}  // namespace hsm::viz
