// Meshes (io/mesh.h, through libhsm_mesh.so): OBJ in metres, COLLADA's unit applied and its
// up_axis ignored, a missing texture a warning, and bad files errors naming them.
#include "hsm/io/mesh.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/mesh_files.h"
#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/limits.h"

namespace hsm::io {
namespace mesh_test {

TEST(Mesh, ObjBoxWithAMissingTexture) {
  hsm::testing::TempDir tmp;
  const std::string p = tmp.path() + "/box.obj";
  hsm::testing::WriteBoxObj(p, -0.05, -0.1, 0, 0.05, 0.1, 0.3, "box.mtl");
  const Mesh m = ReadMesh(p);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_TRUE(m.Min().isApprox(Eigen::Vector3f(-0.05f, -0.1f, 0), 1e-5f));
  EXPECT_TRUE(m.Max().isApprox(Eigen::Vector3f(0.05f, 0.1f, 0.3f), 1e-5f));
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("missing_texture.png"), std::string::npos) << m.warnings[0];
  for (const auto& c : m.colours) EXPECT_TRUE(c.isApprox(Eigen::Vector3f(0.2f, 0.4f, 0.8f)));
}

TEST(Mesh, ColladaUnitIsAppliedAndItsUpAxisIgnored) {
  hsm::testing::TempDir tmp;
  const std::string p = tmp.path() + "/tri.dae";
  hsm::testing::WriteTriangleDae(p);
  const Mesh m = ReadMesh(p);
  ASSERT_EQ(m.triangles.size(), 1u);
  const Eigen::Vector3f ext = m.Max() - m.Min();
  EXPECT_NEAR(ext.x(), 0.1, 1e-6);   // 100 mm
  EXPECT_NEAR(ext.y(), 0.05, 1e-6);  // y stays y
  EXPECT_NEAR(ext.z(), 0.2, 1e-6);   // and z stays up
  // The same data saying Z_UP: assimp's default would turn it to its y-up frame; ignored, it
  // stays as it is.
  const std::string pz = tmp.path() + "/tri-z.dae";
  hsm::testing::WriteTriangleDae(pz, "Z_UP");
  const Eigen::Vector3f ez = ReadMesh(pz).Max() - ReadMesh(pz).Min();
  EXPECT_NEAR(ez.z(), 0.2, 1e-6);
  MeshReadOptions turned;
  turned.ignore_up_axis = false;
  const Mesh t = ReadMesh(pz, turned);
  EXPECT_NEAR((t.Max() - t.Min()).y(), 0.2, 1e-6);
}

TEST(Mesh, BadFilesAreErrorsNamingThem) {
  hsm::testing::TempDir tmp;
  EXPECT_THROW(ReadMesh(tmp.path() + "/none.obj"), IoError);
  const std::string bad = tmp.path() + "/bad.dae";
  hsm::testing::WriteText(bad, "<COLLADA><not closed");
  try {
    ReadMesh(bad);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  const std::string empty = tmp.path() + "/empty.obj";
  hsm::testing::WriteText(empty, "v 0 0 0\nv 1 0 0\n");
  EXPECT_THROW(ReadMesh(empty), DataError);
  // Formats other than OBJ and COLLADA are refused before assimp sees them (its PLY reader can
  // loop without end on a malformed file).
  const std::string ply = tmp.path() + "/tri.PLY";
  hsm::testing::WriteText(ply, "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_TRUE(hsm::testing::ThrowsWith<DataError>(
      [&] { ReadMesh(ply); }, {ply, "reads OBJ (.obj) and COLLADA (.dae) meshes, not '.ply'"}));
}

// The one-triangle COLLADA file (WriteTriangleDae), written again with a piece of its text
// replaced.
class DaeVariants {
 public:
  DaeVariants() : path_(tmp_.path() + "/tri.dae") {
    hsm::testing::WriteTriangleDae(path_);
    good_ = ReadTextFile(path_);
  }
  const std::string& path() const { return path_; }
  const std::string& With(const std::string& from, const std::string& to) const {
    std::string t = good_;
    t.replace(t.find(from), from.size(), to);
    hsm::testing::WriteText(path_, t);
    return path_;
  }

 private:
  hsm::testing::TempDir tmp_;
  std::string path_, good_;
};

// What assimp's COLLADA reader cannot be given (an index list that is not numbers, a count no
// file of that size could hold) is refused before assimp reads it, naming the file and line;
// the same files written cleanly, with spaces in the tags, still read.
TEST(Mesh, ColladaTextAssimpWouldLoopOnIsRefused) {
  const DaeVariants dae;
  const std::string& p = dae.path();
  for (const char* list : {"0 1$2", "0 1&#32;2", "0 1<!-- x -->2", "0 1 2<![CDATA[ ]]>"}) {
    EXPECT_TRUE(hsm::testing::ThrowsWith<DataError>(
        [&] { ReadMesh(dae.With("0 1 2", list)); },
        {p + ":11", "a <p> index list holds", "only integers and white space"}))
        << list;
  }
  EXPECT_TRUE(hsm::testing::ThrowsWith<DataError>(
      [&] { ReadMesh(dae.With("count=\"9\"", "count=\"4000000000\"")); },
      {p + ":6", "count 4000000000 is more than the file's"}));
  EXPECT_TRUE(hsm::testing::ThrowsWith<DataError>(
      [&] { ReadMesh(dae.With("count=\"3\"", "count=\"184467440737095516160\"")); },
      {p + ":7", "count 18446744073709551616"}));
  EXPECT_EQ(ReadMesh(dae.With("<p>0 1 2</p>", "<p >0\t1 2\r\n</p >")).triangles.size(), 1u);
}

// Files on which assimp 5.2 crashes, loops or runs out of memory, past the text checks: each is
// an error naming the file and the limit, and the test process lives on.
TEST(Mesh, WhatAssimpCrashesOrLoopsOnIsAnErrorNotTheEndOfTheProcess) {
  const DaeVariants dae;
  const std::string& p = dae.path();
  const Limits before = CurrentLimits();
  Limits l = before;
  l.max_mesh_seconds = 1;
  l.max_memory_mb = ResidentMemoryMb() + 300;
  SetLimits(l);
  // A node that instances itself: assimp recurses until its stack overflows.
  EXPECT_TRUE(hsm::testing::ThrowsWith<DataError>(
      [&] {
        ReadMesh(dae.With("<instance_geometry url=\"#g\"/>",
                          "<instance_geometry url=\"#g\"/><instance_node url=\"#n\"/>"));
      },
      {p, "assimp crashed reading it ("}));
  // A controller that is its own source: assimp follows it without end.
  EXPECT_TRUE(hsm::testing::ThrowsWith<DataError>(
      [&] {
        ReadMesh(dae.With("<library_visual_scenes>",
                          "<library_controllers><controller id=\"c\"><skin source=\"#c\"/>"
                          "</controller></library_controllers><library_visual_scenes>"));
      },
      {p, "assimp took more than 1 s", "limits.max_mesh_seconds = 1"}));
  // An index list that is not numbers, behind a '>' in an attribute the text check takes for
  // the tag's end: zeros appended until the memory left runs out.
  l.max_mesh_seconds = 120;
  SetLimits(l);
  EXPECT_TRUE(hsm::testing::ThrowsWith<DataError>(
      [&] { ReadMesh(dae.With("<p>0 1 2</p>", "<p sid=\"/>\">0 1$2</p>")); },
      {p, "assimp", "memory", "limits.max_memory_mb"}));
  SetLimits(before);
  EXPECT_EQ(ReadMesh(dae.With("<p>0 1 2</p>", "<p>0 1 2</p>")).triangles.size(), 1u);
}

}  // namespace mesh_test
}  // namespace hsm::io
