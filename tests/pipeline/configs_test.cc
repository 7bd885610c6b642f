// The repository's configs/*.yaml: every one loads strictly (no unknown key, no bad value), and
// configs/mapping.yaml lists exactly the mapping engine's defaults.
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/file.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/mapping/mapping_options.h"
#include "hsm/perception/group_detection.h"
#include "hsm/perception/human_evidence.h"
#include "hsm/pipeline/skeleton_config.h"
#include "hsm/planning/behaviour_table.h"
#include "hsm/planning/planner.h"
#include "hsm/sim/rgbd_render.h"
#include "hsm/sim/simulator.h"

namespace hsm {
namespace {

std::string ConfigsDir() { return std::string(HSM_SOURCE_DIR) + "/configs"; }

std::vector<std::string> RepoConfigs() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(ConfigsDir()))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

mapping::MappingOptions ReadRepoConfig(const std::string& path) {
  const Config c = Config::LoadFile(path);
  mapping::MappingOptions o = mapping::ReadMappingOptions(c.Child("mapping"), DirName(path));
  pipeline::ReadSkeletonConfig(c);
  perception::ReadHumanEvidenceOptions(c.Child("human_evidence"));
  perception::ReadGroupDetectionOptions(c.Child("group_detection"));
  perception::ReadObjectContextTable(c.Child("object_contexts")).ToLogistic(o.labels, "L.");
  planning::ReadBehaviourTable(c.Child("behaviours"));
  planning::ReadPlannerOptions(c.Child("planner"));
  sim::SimulateOptions so;
  sim::ReadSimulateOptions(c.Child("simulate"), &so);
  io::CameraConfig camera;  // hsm render's and extract rgbd's sections
  io::ReadCameraConfig(c.Child("camera"), &camera);
  sim::BodyShape body;
  sim::DepthSensor sensor;
  sim::ReadRenderOptions(c.Child("render"), &body, &sensor);
  c.Finish();
  return o;
}

TEST(RepoConfigFiles, EveryConfigLoadsStrictly) {
  const std::vector<std::string> files = RepoConfigs();
  // At least mapping.yaml, mapping-thesis.yaml and office-demo.yaml.
  EXPECT_GE(files.size(), 3u) << ConfigsDir();
  for (const auto& path : files) {
    SCOPED_TRACE(path);
    try {
      ReadRepoConfig(path);
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << " does not load: " << e.what();
    }
  }
}

TEST(RepoConfigFiles, MappingYamlHoldsExactlyTheDefaults) {
  const std::string path = ConfigsDir() + "/mapping.yaml";
  mapping::MappingOptions read;
  try {
    read = ReadRepoConfig(path);
  } catch (const std::exception& e) {
    FAIL() << path << " does not load: " << e.what();
  }
  EXPECT_EQ(read.ToJson().dump(1), mapping::MappingOptions{}.ToJson().dump(1));
}

TEST(RepoConfigFiles, SkeletonYamlHoldsExactlyTheDefaults) {
  const std::string path = ConfigsDir() + "/skeleton.yaml";
  const Config c = Config::LoadFile(path);
  const pipeline::SkeletonConfig read = pipeline::ReadSkeletonConfig(c);
  c.Finish();
  const pipeline::SkeletonConfig def;
  EXPECT_EQ(read.features.ToJson().dump(1), def.features.ToJson().dump(1));
  EXPECT_EQ(read.train.ToJson().dump(1), def.train.ToJson().dump(1));
  EXPECT_EQ(read.classify.ToJson().dump(1), def.classify.ToJson().dump(1));
}

TEST(RepoConfigFiles, HumanEvidenceYamlHoldsExactlyTheDefaultsAndTable2_1) {
  const Config c = Config::LoadFile(ConfigsDir() + "/human-evidence.yaml");
  const perception::HumanEvidenceOptions read =
      perception::ReadHumanEvidenceOptions(c.Child("human_evidence"));
  const perception::ObjectContextTable table =
      perception::ReadObjectContextTable(c.Child("object_contexts"));
  perception::ReadGroupDetectionOptions(c.Child("group_detection"));  // its own test below
  c.Finish();
  EXPECT_EQ(read.ToJson().dump(1), perception::HumanEvidenceOptions{}.ToJson().dump(1));
  EXPECT_EQ(table.slope, perception::ObjectContextTable{}.slope);
  EXPECT_EQ(table.threshold, perception::ObjectContextTable{}.threshold);
  // Table 2-1: monitors speak for concentrating and tired, sofas for relaxed and social.
  EXPECT_EQ(table.classes.at("monitor").contexts,
            (std::vector<std::string>{"concentrating", "tired"}));
  EXPECT_EQ(table.classes.at("sofa").contexts, (std::vector<std::string>{"relaxed", "social"}));
  EXPECT_EQ(table.classes.size(), 13u);
  const perception::ObjectContextTable thesis = perception::ObjectContextTable::Thesis();
  ASSERT_EQ(table.classes.size(), thesis.classes.size());
  for (const auto& [name, e] : thesis.classes) {
    ASSERT_TRUE(table.classes.count(name)) << name;
    EXPECT_EQ(table.classes.at(name).contexts, e.contexts) << name;
    EXPECT_EQ(table.classes.at(name).oriented, e.oriented) << name;
    EXPECT_EQ(table.classes.at(name).detected_as, e.detected_as) << name;
  }
}

TEST(RepoConfigFiles, HumanEvidenceYamlHoldsExactlyTheGroupDetectionDefaults) {
  const Config c = Config::LoadFile(ConfigsDir() + "/human-evidence.yaml");
  ASSERT_TRUE(c.Has("group_detection"));
  const perception::GroupDetectionOptions read =
      perception::ReadGroupDetectionOptions(c.Child("group_detection"));
  perception::ReadHumanEvidenceOptions(c.Child("human_evidence"));
  perception::ReadObjectContextTable(c.Child("object_contexts"));
  c.Finish();
  // Every field (ToJson writes only the chosen method's).
  EXPECT_EQ(read.FullJson().dump(1), perception::GroupDetectionOptions{}.FullJson().dump(1));
}

}  // namespace
}  // namespace hsm
