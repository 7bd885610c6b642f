// The Washington RGB-D Object Dataset's crop format (io/washington_crop.h): views made here in
// that layout, bad views, and the real apples and balls of $HSM_DATA/objects/uw-rgbd.
#include "hsm/io/washington_crop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/io/image.h"

namespace hsm::io {
namespace washington_test {

using testing::ThrowsWith;

// A 4 x 3 view at corner (300, 200): depth 800 mm except pixel (1, 0) (no reading), the mask on
// the left half.
std::string WriteView(const std::string& dir, const std::string& name = "mug_2_1_6_",
                      const std::string& loc = "300,200\n") {
  std::filesystem::create_directories(dir);
  const std::string prefix = dir + "/" + name;
  cv::Mat depth(3, 4, CV_16UC1, cv::Scalar(800)), colour(3, 4, CV_8UC3, cv::Scalar(10, 20, 30)),
      mask(3, 4, CV_8UC1, cv::Scalar(0));
  depth.at<uint16_t>(0, 1) = 0;
  mask.colRange(0, 2).setTo(1);
  WritePng(prefix + "depthcrop.png", depth);
  WritePng(prefix + "crop.png", colour);
  WritePng(prefix + "maskcrop.png", mask);
  std::ofstream(prefix + "loc.txt") << loc;
  return prefix;
}

TEST(WashingtonCrop, ViewsBecomeOrganisedCloudsInTheCameraFrame) {
  testing::TempDir tmp;
  const std::string prefix = WriteView(tmp.path() + "/mug/mug_2");
  const WashingtonView v = ReadWashingtonView(prefix);
  EXPECT_EQ(v.category, "mug");
  EXPECT_EQ(v.instance, "mug_2");
  EXPECT_EQ(v.video, 1);
  EXPECT_EQ(v.frame, 6);
  EXPECT_EQ(v.x0, 300);
  EXPECT_EQ(v.y0, 200);
  const PointCloud& c = v.cloud;
  ASSERT_EQ(c.width, 4);
  ASSERT_EQ(c.height, 3);
  ASSERT_TRUE(c.organised());
  EXPECT_FALSE(c.Valid(1));  // no reading: NaN, not a point at the camera
  // Pixel (c = 2, r = 1) is image pixel (302, 201): x = (302 - 320) 0.8 / 570.3.
  const size_t i = 1 * 4 + 2;
  EXPECT_NEAR(c.xyz[3 * i], (302 - 320) * 0.8 / 570.3, 1e-6);
  EXPECT_NEAR(c.xyz[3 * i + 1], (201 - 240) * 0.8 / 570.3, 1e-6);
  EXPECT_NEAR(c.xyz[3 * i + 2], 0.8, 1e-6);
  EXPECT_EQ(c.label[0], 1u);
  EXPECT_EQ(c.label[3], 0u);
  EXPECT_EQ(c.rgb[0], 0x1e140au);  // BGR (10, 20, 30) = RGB 0x1e140a
  // Other intrinsics move the points.
  const WashingtonView w = ReadWashingtonView(prefix, {500, 320, 240});
  EXPECT_NEAR(w.cloud.xyz[3 * i], (302 - 320) * 0.8 / 500, 1e-6);
  EXPECT_EQ(FindWashingtonViews(tmp.path()), std::vector<std::string>{prefix});
}

TEST(WashingtonCrop, BadViewsNameTheFile) {
  testing::TempDir tmp;
  const std::string d = tmp.path();
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { ReadWashingtonView(WriteView(d + "/a", "mug_2_1_6_", "300;200\n")); },
      {"loc.txt", "X,Y", "300;200"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { ReadWashingtonView(WriteView(d + "/b", "mug_2_1_6_", "638,200\n")); },
      {"inside the 640 x 480 frame"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadWashingtonView(WriteView(d + "/c", "mug_x_y_")); },
                                    {"<category>_<instance>_<video>_<frame>_"}));
  const std::string p = WriteView(d + "/e");
  WritePng(p + "maskcrop.png", cv::Mat(2, 2, CV_8UC1, cv::Scalar(1)));
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ReadWashingtonView(p); }, {"maskcrop.png: 2 x 2", "4 x 3"}));
  const std::string q = WriteView(d + "/f");
  std::filesystem::remove(q + "loc.txt");
  EXPECT_TRUE(ThrowsWith<IoError>([&] { ReadWashingtonView(q); }, {"loc.txt"}));
  std::filesystem::create_directories(d + "/empty");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { FindWashingtonViews(d + "/empty"); }, {"no *_depthcrop"}));
}

// The real views (counts and depths in $HSM_DATA/objects/README.md): 1,008 of 8 instances; the
// median depth inside each view's mask 0.697 to 0.787 m (the object on the turntable).
TEST(WashingtonCropRealData, ApplesAndBalls) {
  const std::string root = testing::DataDir() + "/objects/uw-rgbd";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "no objects data at " << root;
  const std::vector<std::string> views = FindWashingtonViews(root);
  ASSERT_EQ(views.size(), 1008u);
  int apples = 0;
  for (size_t k = 0; k < views.size(); k += 7) {  // every 7th view keeps the test short
    const WashingtonView v = ReadWashingtonView(views[k]);
    apples += v.category == "apple";
    std::vector<float> z;
    for (size_t i = 0; i < v.cloud.size(); ++i)
      if (v.cloud.label[i] && v.cloud.Valid(i)) z.push_back(v.cloud.xyz[3 * i + 2]);
    ASSERT_FALSE(z.empty()) << views[k];
    std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
    EXPECT_GE(z[z.size() / 2], 0.696) << views[k];
    EXPECT_LE(z[z.size() / 2], 0.788) << views[k];
  }
  EXPECT_GT(apples, 60);
}

}  // namespace washington_test
}  // namespace hsm::io
