// What the hsm binary loads at start: not OpenCV's image codecs (PNG goes through libpng) nor
// its objdetect module (the HOG descriptor is loaded from libhsm_hog.so only when HOG features
// are computed), and a clear error when that library is missing.
#include <filesystem>
#include <sstream>

#include "e2e_util.h"

namespace hsm::e2e {
namespace {

class Startup : public HsmTest {};

// The shared libraries the dynamic loader maps for `hsm` (LD_TRACE_LOADED_OBJECTS, as ldd).
std::vector<std::string> LoadedLibraries(const RunResult& r) {
  std::vector<std::string> libs;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string name;
    if (words >> name) libs.push_back(name);
  }
  return libs;
}

TEST_F(Startup, LoadsNeitherImageCodecsNorObjdetect) {
  const RunResult r = Hsm({"--version"}, {"LD_TRACE_LOADED_OBJECTS=1"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::vector<std::string> libs = LoadedLibraries(r);
  ASSERT_GT(libs.size(), 3u) << r.out;
  for (const std::string& lib : libs)
    for (const char* heavy :
         {"libopencv_imgcodecs", "libopencv_objdetect", "libopencv_dnn", "libprotobuf", "libgdal",
          "libavcodec", "libpcl_", "libboost", "libassimp", "librosbag", "libroscpp", "librostime"})
      EXPECT_EQ(lib.find(heavy), std::string::npos) << lib << " is loaded at start:\n" << r.out;
  EXPECT_LT(libs.size(), 40u) << r.out;  // 149 when OpenCV's codecs were linked
}

TEST_F(Startup, HogWithoutItsLibraryIsAClearError) {
  // A copy of the binary in a folder without libhsm_hog.so, and no HSM_PLUGIN_DIR to find it.
  const std::string bin = P("bin/hsm");
  std::filesystem::create_directories(P("bin"));
  std::filesystem::copy_file(HSM_BINARY, bin);
  std::filesystem::permissions(bin, std::filesystem::perms::owner_all);
  std::filesystem::create_directories(P("seq"));
  WriteFile(P("seq/rgb.txt"), "# no frames\n");
  WriteFile(P("seq/depth.txt"), "# no frames\n");
  const RunResult r = RunProgram(bin, {"extract", "rgbd", P("seq"), "--out", P("out"), "--quiet"},
                                 tmp_.path(), {"HSM_PLUGIN_DIR=" + P("nowhere")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("HOG features need libhsm_hog.so"), std::string::npos) << r;
  EXPECT_NE(r.err.find(P("nowhere") + "/libhsm_hog.so"), std::string::npos) << r;  // tried there
  EXPECT_NE(r.err.find(P("bin") + "/libhsm_hog.so"), std::string::npos) << r;      // and beside
  // With the library's folder named, the same command gets past loading it.
  const RunResult ok =
      RunProgram(bin, {"extract", "rgbd", P("seq"), "--out", P("out2"), "--quiet"}, tmp_.path(),
                 {"HSM_PLUGIN_DIR=" + std::filesystem::path(HSM_BINARY).parent_path().string()});
  EXPECT_EQ(ok.err.find("libhsm_hog.so"), std::string::npos) << ok;
}

TEST_F(Startup, PlanesWithoutTheirLibraryIsAClearError) {
  // A copy of the binary in a folder without libhsm_pcl.so (PCL), and no HSM_PLUGIN_DIR.
  const std::string bin = P("bin/hsm");
  std::filesystem::create_directories(P("bin"));
  std::filesystem::copy_file(HSM_BINARY, bin);
  std::filesystem::permissions(bin, std::filesystem::perms::owner_all);
  std::string pcd = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 30\nHEIGHT 30\nDATA ascii\n";
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 30; ++u)
      pcd += std::to_string(0.01 * u) + " " + std::to_string(0.01 * v) + " 1\n";
  WriteFile(P("flat.pcd"), pcd);
  const RunResult r =
      RunProgram(bin, {"extract", "objects", P("flat.pcd"), "--out", P("out"), "--quiet"},
                 tmp_.path(), {"HSM_PLUGIN_DIR=" + P("nowhere")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("Planes of point clouds need libhsm_pcl.so"), std::string::npos) << r;
  EXPECT_NE(r.err.find(P("bin") + "/libhsm_pcl.so"), std::string::npos) << r;
  const RunResult ok = RunProgram(
      bin, {"extract", "objects", P("flat.pcd"), "--out", P("out2"), "--quiet"}, tmp_.path(),
      {"HSM_PLUGIN_DIR=" + std::filesystem::path(HSM_BINARY).parent_path().string()});
  EXPECT_EQ(ok.exit_code, 0) << ok;
}

TEST_F(Startup, BagsWithoutTheirLibraryIsAClearError) {
  // A copy of the binary in a folder with libhsm_hog.so (extract rgbd loads it first) but
  // without libhsm_rosbag.so (rosbag), and no HSM_PLUGIN_DIR.
  const std::string bin = P("bin/hsm");
  std::filesystem::create_directories(P("bin"));
  std::filesystem::copy_file(HSM_BINARY, bin);
  std::filesystem::permissions(bin, std::filesystem::perms::owner_all);
  std::filesystem::copy_file(std::filesystem::path(HSM_BINARY).parent_path() / "libhsm_hog.so",
                             P("bin/libhsm_hog.so"));
  WriteFile(P("x.bag"), "#ROSBAG V2.0\n");
  const RunResult r = RunProgram(bin,
                                 {"extract", "rgbd", "--bag", P("x.bag"), "--depth-topic", "/d",
                                  "--rgb-topic", "/c", "--out", P("out"), "--quiet"},
                                 tmp_.path(), {"HSM_PLUGIN_DIR=" + P("nowhere")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("ROS bags need libhsm_rosbag.so"), std::string::npos) << r;
  EXPECT_NE(r.err.find(P("bin") + "/libhsm_rosbag.so"), std::string::npos) << r;
}

}  // namespace
}  // namespace hsm::e2e
