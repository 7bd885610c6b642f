// `hsm render` on real skeleton motion (Florence 3D): the TUM layout it writes reads back, with
// masks and ground-truth skeletons; determinism per seed; bad input.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "e2e/e2e_util.h"
#include "hsm/io/rgbd_sequence.h"

namespace hsm::e2e {
namespace {

const std::string kFlorence = DataDir() + "/skeletons/florence";

RunResult Render(const TempDir& tmp, const std::string& out, const std::string& seed,
                 std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {
      "render", "--skeletons",  kFlorence, "--format", "florence", "--views",
      "2",      "--max-frames", "3",       "--stride", "4",        "--people",
      "2",      "--seed",       seed,      "--out",    out,        "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return RunHsm(args, tmp.path());
}

TEST(Render, FlorenceViewsReadBackAsTumSequencesWithMasksAndSkeletons) {
  if (!Exists(kFlorence)) GTEST_SKIP() << kFlorence << " is not there";
  TempDir tmp;
  const std::string out = tmp.path() + "/r";
  const RunResult r = Render(tmp, out, "5");
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json index = ReadJson(out + "/render.json");
  EXPECT_EQ(index["format"], "hsm.render");
  ASSERT_EQ(index["sequences"].size(), 1u);
  const Json& views = index["sequences"][0]["views"];
  ASSERT_EQ(views.size(), 2u);
  EXPECT_DOUBLE_EQ(views[1]["angle_deg"].get<double>(), 180.0);
  for (const Json& v : views) {
    const std::string dir = out + "/" + v["dir"].get<std::string>();
    const io::RgbdSequence seq = io::OpenRgbdSequence(dir, io::CameraConfigOfSequence(dir));
    ASSERT_EQ(seq.frames.size(), 3u);
    EXPECT_EQ(seq.camera.width, 640);
    const std::vector<std::string> skel = ReadLines(dir + "/skeleton.jsonl");
    ASSERT_GE(skel.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
      const io::RgbdImages img = io::LoadRgbdFrame(seq, i);
      EXPECT_GT(img.valid_depth, 640 * 480 / 4);
      const Json rec = Json::parse(skel[i]);
      EXPECT_DOUBLE_EQ(rec["t"].get<double>(), seq.frames[i].t_rgb);
      ASSERT_EQ(rec["people"].size(), 2u);
      // The first person stands 1.5 m in front: its head projects into the image, at about
      // 1.5 m, and the mask holds a good part of the image.
      const Json& p = rec["people"][0];
      EXPECT_GT(p["mask_pixels"].get<int>(), 640 * 480 / 20);
      const double z = p["camera_m"][0][2].get<double>();
      EXPECT_GT(z, 1.0);
      EXPECT_LT(z, 2.0);
      const std::string mask = ReadFile(dir + "/" + rec["mask"].get<std::string>());
      EXPECT_EQ(mask.substr(0, 8), kPngSignature);
    }
  }
  // Same seed, same bytes; another seed, other noise.
  const std::string again = tmp.path() + "/again", other = tmp.path() + "/other";
  ASSERT_EQ(Render(tmp, again, "5").exit_code, 0);
  ASSERT_EQ(Render(tmp, other, "6").exit_code, 0);
  const std::string d = views[0]["dir"].get<std::string>();
  const io::RgbdSequence seq =
      io::OpenRgbdSequence(out + "/" + d, io::CameraConfigOfSequence(out + "/" + d));
  const std::string depth = "/" + d + "/" + seq.frames[1].depth_path;
  EXPECT_EQ(ReadFile(out + depth), ReadFile(again + depth));
  EXPECT_NE(ReadFile(out + depth), ReadFile(other + depth));
}

TEST(Render, BadInputIsAClearError) {
  if (!Exists(kFlorence)) GTEST_SKIP() << kFlorence << " is not there";
  TempDir tmp;
  RunResult r = Render(tmp, tmp.path() + "/a", "1", {"--views", "0"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("--views"), std::string::npos) << r;
  r = Render(tmp, tmp.path() + "/b", "1", {"--sequence", "no_such_sequence"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("no_such_sequence"), std::string::npos) << r;
  const std::string cfg = tmp.path() + "/cam.yaml";
  WriteFile(cfg, "camera:\n  fx: 0\n");
  r = Render(tmp, tmp.path() + "/c", "1", {"--config", cfg});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("camera.fx"), std::string::npos) << r;
  WriteFile(cfg, "render:\n  sensor: {edge_jump: 1}\n");
  r = Render(tmp, tmp.path() + "/d", "1", {"--config", cfg});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("edge_jump"), std::string::npos) << r;
}

}  // namespace
}  // namespace hsm::e2e
