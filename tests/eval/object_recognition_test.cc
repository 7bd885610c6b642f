// The recognition protocol (eval/object_recognition.h) on synthetic spheres and discs: every
// trial holds out one group of each category and trains without it, every Table 4-1 row is
// scored, the shapes are told apart, and impossible protocols are errors.
#include "hsm/eval/object_recognition.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <set>

#include "common/mesh_files.h"
#include "common/object_views.h"
#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::eval {
namespace object_recognition_test {

// Three groups (sizes) per shape, four views each (tilts).
RecognitionSet ShapeSet(int groups = 3) {
  RecognitionSet s;
  s.title = "shapes";
  for (int g = 0; g < groups; ++g) {
    const double r = 0.025 + 0.01 * g;
    for (int sphere = 0; sphere < 2; ++sphere) {
      for (double tilt : {0.1, 0.3, 0.5, 0.7}) {
        RecognitionView v;
        v.category = sphere ? "sphere" : "disc";
        v.group = v.category + "_" + std::to_string(g);
        v.name = v.group + "/" + std::to_string(tilt);
        v.cloud = testing::ObjectView(sphere, r, 0.7, tilt);
        s.views.push_back(std::move(v));
      }
    }
  }
  s.categories = {"disc", "sphere"};
  return s;
}

RecognitionOptions SmallOptions() {
  RecognitionOptions o;
  o.descriptor.maps.image_px = 32;
  o.descriptor.maps.spin_grid = 8;
  o.descriptor.maps.max_points = 300;
  o.descriptor.coding.atoms = 16;
  o.descriptor.coding.iterations = 4;
  o.descriptor.coding.max_samples = 2000;
  o.descriptor.patches_per_view = 80;
  o.vfh.max_points = 300;
  o.trials = 3;
  return o;
}

TEST(ObjectRecognition, TrialsHoldOutOneGroupPerCategoryAndScoreEveryRow) {
  const RecognitionSet s = ShapeSet();
  int ticks = 0, last = 0, total = 0;
  const RecognitionReport r = RunRecognitionProtocol(s, SmallOptions(), [&](int d, int t) {
    ++ticks;
    EXPECT_GE(d, last);
    last = d;
    total = t;
  });
  EXPECT_EQ(last, total);
  EXPECT_GT(ticks, 0);
  ASSERT_EQ(r.held_out.size(), 3u);
  for (const auto& held : r.held_out) {
    ASSERT_EQ(held.size(), 2u);
    EXPECT_EQ(held[0].rfind("disc_", 0), 0u);
    EXPECT_EQ(held[1].rfind("sphere_", 0), 0u);
  }
  ASSERT_EQ(r.rows.size(), 7u);
  EXPECT_EQ(r.rows[4].features.name, "VFH");
  for (const auto& row : r.rows) {
    ASSERT_EQ(row.accuracy.size(), 3u);
    EXPECT_EQ(row.pooled.total(), 3 * 8);  // 4 views of each held-out group
  }
  // Shape tells a sphere from a disc of any size.
  for (int row : {1, 3, 6}) {
    for (double a : r.rows[row].accuracy) EXPECT_EQ(a, 1.0) << r.rows[row].features.name;
  }
  EXPECT_NE(r.Markdown().find("| HSSD + Intensity + Depth HSSL |"), std::string::npos);
  EXPECT_EQ(r.ToJson()["rows"].size(), 7u);
  EXPECT_GT(r.dictionary_s, 0);
}

TEST(ObjectRecognition, WithoutColourTheIntensityRowsAreLeftOut) {
  RecognitionSet s = ShapeSet();
  for (auto& v : s.views) v.cloud.rgb.clear();
  RecognitionOptions o = SmallOptions();
  o.trials = 1;
  const RecognitionReport r = RunRecognitionProtocol(s, o);
  ASSERT_EQ(r.rows.size(), 4u);
  for (const auto& row : r.rows) {
    for (const auto& b : row.features.blocks) EXPECT_NE(b, "intensity");
  }
}

TEST(ObjectRecognition, TooFewGroupsToHoldOutIsAnError) {
  const RecognitionSet s = ShapeSet(2);
  RecognitionOptions o = SmallOptions();
  o.hold_out = 2;
  try {
    RunRecognitionProtocol(s, o);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("'disc' has 2 groups"), std::string::npos) << e.what();
  }
  o.trials = 0;
  EXPECT_THROW(RunRecognitionProtocol(s, o), ConfigError);
}

TEST(ObjectRecognition, RenderedMeshViewsAreGroupedByCameraHeight) {
  hsm::testing::TempDir tmp;
  std::filesystem::create_directories(tmp.path() + "/cube");
  std::filesystem::create_directories(tmp.path() + "/bar/meshes");  // Gazebo's layout
  std::filesystem::create_directories(tmp.path() + "/building");
  hsm::testing::WriteBoxObj(tmp.path() + "/cube/cube.obj", 0, 0, 0, 0.1, 0.1, 0.1);
  hsm::testing::WriteBoxObj(tmp.path() + "/bar/meshes/bar.obj", 0, 0, 0, 0.25, 0.05, 0.05);
  hsm::testing::WriteBoxObj(tmp.path() + "/building/b.obj", 0, 0, 0, 1, 1, 0.75);  // a desk
  const auto meshes = FindMeshes(tmp.path());
  ASSERT_EQ(meshes.size(), 3u);
  EXPECT_EQ(meshes[0].category, "bar");
  MeshSetOptions mo;
  mo.azimuths = 4;
  mo.elevations_deg = {30, 60};
  std::vector<std::string> warnings;
  const RecognitionSet s = RenderMeshSet(meshes, mo, &warnings);
  ASSERT_EQ(s.categories, (std::vector<std::string>{"bar", "cube"}));
  EXPECT_EQ(s.views.size(), 16u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("b.obj: left out"), std::string::npos) << warnings[0];
  std::set<std::string> groups;
  for (const auto& v : s.views) {
    groups.insert(v.group);
    int on = 0;
    for (uint32_t l : v.cloud.label) on += l != 0;
    EXPECT_GE(on, 50) << v.name;
    EXPECT_EQ(v.cloud.rgb.size(), v.cloud.size());
  }
  EXPECT_EQ(groups, (std::set<std::string>{"bar/elevation-30", "bar/elevation-60",
                                           "cube/elevation-30", "cube/elevation-60"}));
  // Held-out camera heights: a bar is mostly still told from a cube (16-word dictionaries of
  // 4 views: a view or two may go wrong), far above chance.
  RecognitionOptions o = SmallOptions();
  o.trials = 2;
  const RecognitionReport r = RunRecognitionProtocol(s, o);
  for (double a : r.rows[1].accuracy) EXPECT_GE(a, 0.75);  // HSSD
  // The same seed renders the same views.
  std::vector<std::string> w2;
  const RecognitionSet again = RenderMeshSet(meshes, mo, &w2);
  const auto& x1 = again.views[5].cloud.xyz;
  const auto& x0 = s.views[5].cloud.xyz;  // NaN where no depth: compare the bytes
  ASSERT_EQ(x1.size(), x0.size());
  EXPECT_EQ(std::memcmp(x1.data(), x0.data(), x0.size() * sizeof(float)), 0);
  // A mesh in millimetres read as metres: an error naming it.
  std::filesystem::create_directories(tmp.path() + "/mm");
  hsm::testing::WriteBoxObj(tmp.path() + "/mm/mm.obj", 0, 0, 0, 100, 100, 100);
  try {
    RenderMeshSet(FindMeshes(tmp.path()), mo, &w2);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("mm.obj: the mesh's largest extent is 100 m"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace object_recognition_test
}  // namespace hsm::eval
