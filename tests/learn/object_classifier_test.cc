// Object descriptors and the classifier (learn/object_descriptor.h, object_classifier.h) on
// synthetic spheres and discs: blocks have the documented size and length, a classifier trained
// on some sizes recognises others, and the model round-trips through JSON.
#include "hsm/learn/object_classifier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/object_views.h"
#include "hsm/core/distribution.h"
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

// The second layer (§4.1.1.1): blocks of 21 cells of the second dictionary's words, unit length,
// the same after a JSON round trip; a classifier on them still tells spheres from discs.
TEST(ObjectDescriptor, TheSecondLayerPoolsItsOwnWordsAndRoundTrips) {
  const Views v = MakeViews({0.025, 0.035, 0.05});
  ObjectDescriptorOptions o = SmallOptions();
  o.layers = 2;
  o.layer2_dims = 24;
  o.layer2_atoms = 20;
  const auto channels = ChannelsOfBlocks({"hssd", "depth"});
  const ObjectDescriptor d = ObjectDescriptor::Learn(v.ptrs, v.names, channels, o);
  EXPECT_EQ(d.BlockSize(), 21 * 20);
  const ObjectDescriptor back = ObjectDescriptor::FromJson(d.ToJson());
  for (ObjectChannel c : channels) {
    const auto b = d.Block(v.clouds[1], c, "v");
    ASSERT_EQ(static_cast<int>(b.size()), d.BlockSize());
    double n = 0;
    for (float x : b) n += x * x;
    EXPECT_NEAR(n, 1, 1e-4);
    EXPECT_EQ(back.Block(v.clouds[1], c, "v"), b);
  }
  Json j = d.ToJson();
  j["layer2"].erase(0);
  EXPECT_THROW(ObjectDescriptor::FromJson(j), DataError);
  o.layer2_dims = 16 * 16 * 16 + 1;  // more components than a grouped signal has values
  EXPECT_THROW(o.Check(), ConfigError);

  const Views test = MakeViews({0.03, 0.045});
  o.layer2_dims = 24;
  const ObjectClassifier m = ObjectClassifier::Train(v.ptrs, v.names, v.labels, {"sphere", "disc"},
                                                     {"hssd", "depth"}, o, {}, {});
  int correct = 0;
  for (size_t i = 0; i < test.clouds.size(); ++i) {
    correct += m.Predict(test.clouds[i], test.names[i]) == test.labels[i];
  }
  EXPECT_GE(correct, static_cast<int>(test.clouds.size()) - 1);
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

// Block weights by inner cross-validation: one block keeps weight 1; when every setting is right
// on every held-out view, the equal weights stay; a block that only tells training groups apart
// (each group's own direction, so nothing carries over to a held-out group) is weighted down
// beside one that separates the classes weakly.
// A standard normal draw (Box-Muller).
double Gaussian(Rng& rng) {
  const double u = 1 - rng.Uniform01(), v = rng.Uniform01();
  return std::sqrt(-2 * std::log(u)) * std::cos(2 * M_PI * v);
}

TEST(ObjectClassifier, BlockWeightsComeFromHeldOutGroups) {
  std::vector<std::vector<std::vector<float>>> views;
  std::vector<int> labels;
  std::vector<std::string> groups;
  Rng rng(3);
  for (int g = 0; g < 8; ++g) {
    for (int k = 0; k < 12; ++k) {
      const int y = g % 2;  // a group is one instance, of one class
      // Block 0: the class on the first axis, under noise of the same size.
      std::vector<float> a{static_cast<float>((y ? 1 : -1) + 1.2 * Gaussian(rng)),
                           static_cast<float>(Gaussian(rng)), static_cast<float>(Gaussian(rng))};
      // Block 1: the group's own axis, exactly.
      std::vector<float> b(8, 0.0f);
      b[static_cast<size_t>(g)] = 1;
      ScaleToUnitLength(&a);
      views.push_back({a, b});
      labels.push_back(y);
      groups.push_back(internal::Concat("g", g));
    }
  }
  const LinearSvmOptions svm;
  std::vector<std::vector<std::vector<float>>> one;
  for (const auto& v : views) one.push_back({v[0]});
  EXPECT_EQ(ChooseBlockWeights(one, labels, groups, 2, svm), std::vector<double>{1});
  std::vector<std::vector<std::vector<float>>> same;
  for (size_t i = 0; i < views.size(); ++i) {
    std::vector<float> clean{labels[i] ? 1.0f : -1.0f};
    same.push_back({clean, clean});
  }
  EXPECT_EQ(ChooseBlockWeights(same, labels, groups, 2, svm), (std::vector<double>{1, 1}));
  const std::vector<double> w = ChooseBlockWeights(views, labels, groups, 2, svm);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], 1);
  EXPECT_LT(w[1], 1);
  EXPECT_THROW(ParseBlockWeighting("cv"), ConfigError);
  // Train with inner-cv weights: one per block, kept by the model's JSON.
  const Views train = MakeViews({0.025, 0.035, 0.05});
  std::vector<std::string> groups_of;
  for (size_t i = 0; i < train.names.size(); ++i) groups_of.push_back(internal::Concat(i % 4));
  const ObjectClassifier m = ObjectClassifier::Train(
      train.ptrs, train.names, train.labels, {"sphere", "disc"}, {"hssd", "depth"}, SmallOptions(),
      {}, {}, 1, {}, groups_of, 3, BlockWeighting::kInnerCv);
  ASSERT_EQ(m.weights.size(), 2u);
  EXPECT_EQ(*std::max_element(m.weights.begin(), m.weights.end()), 1);
  EXPECT_EQ(ObjectClassifier::FromJson(m.ToJson()).weights, m.weights);
  Json bad = m.ToJson();
  bad["weights"] = {1.0};
  EXPECT_THROW(ObjectClassifier::FromJson(bad), DataError);
  EXPECT_EQ(ParseBlockWeighting("equal"), BlockWeighting::kEqual);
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
