// Object descriptors and the classifier (learn/object_descriptor.h, object_classifier.h) on
// synthetic spheres and discs: blocks have the documented size and length, a classifier trained
// on some sizes recognises others, and the model round-trips through JSON.
#include "hsm/learn/object_classifier.h"

#include <gtest/gtest.h>

#include "common/object_views.h"
#include "hsm/core/error.h"

namespace hsm::learn {
namespace object_classifier_test {

ObjectDescriptorOptions SmallOptions() {
  ObjectDescriptorOptions o;
  o.maps.image_px = 32;
  o.maps.spin_grid = 8;
  o.maps.max_points = 400;
  o.coding.atoms = 16;
  o.coding.iterations = 5;
  o.coding.max_samples = 3000;
  o.patches_per_view = 100;
  return o;
}

struct Views {
  std::vector<io::PointCloud> clouds;
  std::vector<const io::PointCloud*> ptrs;
  std::vector<std::string> names;
  std::vector<int> labels;
};

// Spheres (label 0) and discs (1) of the given radii, tilts 0.2 and 0.6 rad.
Views MakeViews(const std::vector<double>& radii) {
  Views v;
  for (double r : radii) {
    for (double tilt : {0.2, 0.6}) {
      for (int sphere = 1; sphere >= 0; --sphere) {
        v.clouds.push_back(testing::ObjectView(sphere, r, 0.7, tilt));
        v.names.push_back((sphere ? "sphere-" : "disc-") + std::to_string(v.names.size()));
        v.labels.push_back(sphere ? 0 : 1);
      }
    }
  }
  for (const auto& c : v.clouds) v.ptrs.push_back(&c);
  return v;
}

TEST(ObjectDescriptor, BlocksArePyramidsOfUnitLength) {
  const Views v = MakeViews({0.03, 0.04});
  const auto channels = ChannelsOfBlocks({"hssd", "depth", "intensity"});
  const ObjectDescriptor d = ObjectDescriptor::Learn(v.ptrs, v.names, channels, SmallOptions());
  EXPECT_EQ(d.BlockSize(), 21 * 16);
  EXPECT_EQ(d.dictionary(ObjectChannel::kSpin).dim(), 256);
  EXPECT_EQ(d.dictionary(ObjectChannel::kDepth).dim(), 64);
  for (ObjectChannel c : channels) {
    const auto b = d.Block(v.clouds[0], c, "v");
    ASSERT_EQ(static_cast<int>(b.size()), d.BlockSize());
    double n = 0;
    for (float x : b) {
      EXPECT_GE(x, 0);  // max |s|
      n += x * x;
    }
    EXPECT_NEAR(n, 1, 1e-4);
  }
  EXPECT_EQ(d.Compute(v.clouds[0], "v").size(), 3u * d.BlockSize());
}

TEST(ObjectClassifier, RecognisesSizesItWasNotTrainedOnAndRoundTrips) {
  const Views train = MakeViews({0.025, 0.035, 0.05});
  const Views test = MakeViews({0.03, 0.045});
  for (const std::vector<std::string>& blocks :
       {std::vector<std::string>{"hssd"}, std::vector<std::string>{"hssd", "depth", "vfh"}}) {
    const ObjectClassifier m = ObjectClassifier::Train(
        train.ptrs, train.names, train.labels, {"sphere", "disc"}, blocks, SmallOptions(), {}, {});
    int correct = 0;
    for (size_t i = 0; i < test.clouds.size(); ++i) {
      correct += m.Predict(test.clouds[i], test.names[i]) == test.labels[i];
    }
    EXPECT_EQ(correct, static_cast<int>(test.clouds.size())) << blocks.size();
    const ObjectClassifier back = ObjectClassifier::FromJson(m.ToJson());
    EXPECT_EQ(back.Features(test.clouds[1], "v"), m.Features(test.clouds[1], "v"));
    std::vector<double> p;
    back.Predict(test.clouds[1], "v", &p);
    ASSERT_EQ(p.size(), 2u);
    EXPECT_NEAR(p[0] + p[1], 1, 1e-9);
  }
}

TEST(ObjectClassifier, BadBlocksAndModelsAreErrors) {
  EXPECT_THROW(ChannelsOfBlocks({}), ConfigError);
  EXPECT_THROW(ChannelsOfBlocks({"hssd", "hssd"}), ConfigError);
  EXPECT_THROW(ChannelsOfBlocks({"colour"}), ConfigError);
  EXPECT_TRUE(ChannelsOfBlocks({"vfh"}).empty());
  Json j = {{"format", "hsm.object-model"}, {"version", 2}};
  EXPECT_THROW(ObjectClassifier::FromJson(j), DataError);
}

}  // namespace object_classifier_test
}  // namespace hsm::learn
