// End-to-end tests of hsm on bad input: each exits with the documented code (1 data error, 2
// usage or config error), names the file (and line or key) on stderr, and writes no output.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "e2e_util.h"

namespace hsm::e2e {
namespace {

// Two good place records; a test appends its bad third line.
const char kGoodRecords[] =
    R"({"t": 0, "robot": "r1", "place": "kitchen", "evidence": [{"source": "S", "dist": [0.1, 0.1, 0.5, 0.1, 0.1, 0.1]}], "truth": "relaxed"})"
    "\n"
    R"({"t": 60, "robot": "r1", "place": "desk_0", "evidence": [{"source": "S", "dist": [0.5, 0.1, 0.1, 0.1, 0.1, 0.1]}]})"
    "\n";

class BadInput : public HsmTest {
 protected:
  // Asserts the failure: exit code, "hsm: error: " on stderr (unless `hsm_prefix` is false, for
  // command-line errors reported by the parser), every fragment on stderr, and no `out` folder.
  void ExpectFailure(const RunResult& r, int exit_code, const std::vector<std::string>& fragments,
                     const std::string& out, bool hsm_prefix = true) const {
    EXPECT_EQ(r.exit_code, exit_code) << r;
    if (hsm_prefix) {
      EXPECT_TRUE(StartsWith(r.err, "hsm: error: ")) << r;
    }
    for (const auto& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << f << "\n" << r;
    EXPECT_FALSE(Exists(out)) << out << " was written\n" << r;
  }

  // A log of the two good records and `third`.
  std::string Log(const std::string& third) const {
    const std::string path = P("log.jsonl");
    WriteFile(path, std::string(kGoodRecords) + third + "\n");
    return path;
  }

  // A ROS map_server YAML of a 10 x 10 PGM image with `data_bytes` bytes of data.
  void WriteMap(const std::string& yaml, const std::string& yaml_name, int data_bytes) const {
    WriteFile(P(yaml_name), yaml);
    WriteFile(P("t.pgm"), "P5\n10 10\n255\n" + std::string(data_bytes, '\xfe'));
  }

  // A timeline folder P(name) from its four files' contents.
  std::string Timeline(const std::string& name, const std::string& activity_min,
                       const std::string& location_min, const std::string& activity_names,
                       const std::string& location_names) const {
    const std::string dir = P(name);
    std::filesystem::create_directories(dir);
    WriteFile(dir + "/activity.min", activity_min);
    WriteFile(dir + "/location.min", location_min);
    WriteFile(dir + "/activity.names", activity_names);
    WriteFile(dir + "/location.names", location_names);
    return dir;
  }

  static std::string Repeat(const std::string& line, int n) {
    std::string s;
    for (int i = 0; i < n; ++i) s += line;
    return s;
  }
};

// ---- configs, maps and command lines ---------------------------------------------------------

TEST_F(BadInput, ConfigWithAnUnknownKeyNamesItsPath) {
  WriteFile(P("bad.yaml"), "mapping:\n  historical:\n    methd: bayes\n");
  const RunResult r = Hsm({"map-replay", "--log", Log(R"({"t": 120, "place": "kitchen"})"),
                           "--config", P("bad.yaml"), "--out", P("out")});
  ExpectFailure(r, 2, {P("bad.yaml"), "mapping.historical.methd", "unknown key"}, P("out"));
}

TEST_F(BadInput, ConfigWithAnUnknownKeyFailsEvalTimelineToo) {
  WriteFile(P("bad.yaml"), "mapping:\n  historical:\n    methd: bayes\n");
  const std::string tl = Timeline("tl", Repeat("1\n", 10), Repeat("1\n", 10), "None\nA\n", "L\n");
  const RunResult r = Hsm({"eval", "timeline", tl, "--config", P("bad.yaml"), "--out", P("out")});
  ExpectFailure(r, 2, {P("bad.yaml"), "mapping.historical.methd", "unknown key"}, P("out"));
}

TEST_F(BadInput, MissingLogFileIsAUsageError) {
  const RunResult r = Hsm({"map-replay", "--log", P("missing.jsonl"), "--out", P("out")});
  ExpectFailure(r, 2, {"--log", P("missing.jsonl")}, P("out"), false);
}

TEST_F(BadInput, PgmShorterThanItsHeaderIsADataErrorNamingThePgm) {
  WriteMap(
      "image: t.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
      "t.yaml", 50);
  const RunResult r = Hsm({"map-replay", "--log", Log(R"({"t": 120, "place": "kitchen"})"), "--map",
                           P("t.yaml"), "--out", P("out")});
  ExpectFailure(r, 1, {P("t.pgm"), "100 data bytes", "only 50"}, P("out"));
}

TEST_F(BadInput, MapYamlWithoutResolutionIsAConfigErrorNamingTheKey) {
  WriteMap("image: t.pgm\norigin: [0, 0, 0]\nnegate: 0\n", "nores.yaml", 100);
  const RunResult r = Hsm({"map-replay", "--log", Log(R"({"t": 120, "place": "kitchen"})"), "--map",
                           P("nores.yaml"), "--out", P("out")});
  ExpectFailure(r, 2, {P("nores.yaml"), "resolution"}, P("out"));
}

// ---- timelines -------------------------------------------------------------------------------

TEST_F(BadInput, TimelineFilesOfDifferentLengthsAreADataError) {
  const std::string tl =
      Timeline("tl", Repeat("1\n", 1440), Repeat("2\n", 1000), "None\nWork\nSleep\n", "A\nB\n");
  const RunResult e = Hsm({"eval", "timeline", tl, "--classifiers", "0.8", "--out", P("out")});
  ExpectFailure(e, 1, {tl + "/activity.min", tl + "/location.min", "1440", "1000"}, P("out"));
  const RunResult m = Hsm({"map-replay", "--timeline", tl, "--out", P("out")});
  ExpectFailure(m, 1, {tl + "/activity.min", tl + "/location.min", "1440", "1000"}, P("out"));
}

TEST_F(BadInput, ActivityNamesWithFewerNamesThanIdsIsADataErrorNamingTheLine) {
  // Ids 0..2 are used (line 5 has id 2), activity.names has two names.
  const std::string tl =
      Timeline("tl", "0\n1\n1\n0\n2\n1\n", Repeat("1\n", 6), "None\nWork\n", "Office\n");
  const RunResult e = Hsm({"eval", "timeline", tl, "--classifiers", "0.8", "--out", P("out")});
  ExpectFailure(e, 1, {tl + "/activity.min:5:", tl + "/activity.names"}, P("out"));
  const RunResult m = Hsm({"map-replay", "--timeline", tl, "--out", P("out")});
  ExpectFailure(m, 1, {tl + "/activity.min:5:", tl + "/activity.names"}, P("out"));
}

// ---- observation-log records -----------------------------------------------------------------

TEST_F(BadInput, NegativeProbabilityNamesFileAndLine) {
  const std::string log = Log(
      R"({"t": 120, "place": "kitchen", "evidence": [{"source": "S", "dist": [-0.1, 0.1, 0.5, 0.3, 0.1, 0.1]}]})");
  const RunResult r = Hsm({"map-replay", "--log", log, "--out", P("out")});
  ExpectFailure(r, 1, {log + ":3: ", "evidence[0].dist", "-0.1"}, P("out"));
}

TEST_F(BadInput, DistributionSummingTo1Point2NamesFileAndLine) {
  const std::string log = Log(
      R"({"t": 120, "place": "kitchen", "evidence": [{"source": "S", "dist": [0.3, 0.1, 0.5, 0.1, 0.1, 0.1]}]})");
  const RunResult r = Hsm({"map-replay", "--log", log, "--out", P("out")});
  ExpectFailure(r, 1, {log + ":3: ", "evidence[0].dist", "sum to 1.2"}, P("out"));
}

TEST_F(BadInput, UnknownRecordKeyNamesFileLineAndKey) {
  const std::string log = Log(R"({"t": 120, "place": "kitchen", "colour": "red"})");
  const RunResult r = Hsm({"map-replay", "--log", log, "--out", P("out")});
  ExpectFailure(r, 1, {log + ":3: ", "unknown key 'colour'"}, P("out"));
}

TEST_F(BadInput, WrongNumberOfProbabilitiesNamesFileAndLine) {
  const std::string log =
      Log(R"({"t": 120, "place": "kitchen", "evidence": [{"source": "S", "dist": [0.5, 0.5]}]})");
  const RunResult r = Hsm({"map-replay", "--log", log, "--out", P("out")});
  ExpectFailure(r, 1, {log + ":3: ", "evidence[0].dist", "has 2 values, expected 6"}, P("out"));
}

TEST_F(BadInput, TimestampGoingBackwardsNamesFileAndLine) {
  const std::string log = Log(R"({"t": 30, "place": "kitchen"})");
  const RunResult r = Hsm({"map-replay", "--log", log, "--out", P("out")});
  ExpectFailure(r, 1, {log + ":3: ", "t = 30 goes backwards"}, P("out"));
}

TEST_F(BadInput, UnknownPlaceInANamedPlacesReplayNamesTheLine) {
  WriteFile(P("places.yaml"),
            "places:\n  - {name: desk_0, pose: [3.0, 11.6, 1.5708]}\n"
            "  - {name: kitchen, pose: [12.0, 2.0, -1.5708]}\n");
  const std::string log = Log(
      R"({"t": 120, "place": "attic", "evidence": [{"source": "S", "dist": [0.5, 0.1, 0.1, 0.1, 0.1, 0.1]}]})");
  const RunResult r =
      Hsm({"map-replay", "--log", log, "--places", P("places.yaml"), "--out", P("out")});
  ExpectFailure(r, 1, {log + ":3: ", "unknown place 'attic'"}, P("out"));
}

// A failed replay writes no final maps; the snapshots it had written by then are kept on purpose
// (complete, resumable map files: a long replay that fails late loses nothing).
TEST_F(BadInput, FailedReplayKeepsOnlyCompleteSnapshots) {
  WriteFile(P("places.yaml"),
            "places:\n  - {name: desk_0, pose: [3.0, 11.6, 1.5708]}\n"
            "  - {name: kitchen, pose: [12.0, 2.0, -1.5708]}\n");
  const std::string log = Log(R"({"t": 30, "place": "kitchen"})");
  const RunResult r = Hsm({"map-replay", "--log", log, "--places", P("places.yaml"),
                           "--snapshot-every", "1", "--out", P("out")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find(log + ":3: "), std::string::npos) << r;
  EXPECT_FALSE(Exists(P("out/maps.json")));
  EXPECT_FALSE(Exists(P("out/replay.json")));
  ASSERT_TRUE(Exists(P("out/snapshots/maps-2.json")));
  EXPECT_FALSE(Exists(P("out/snapshots/maps-3.json")));
  EXPECT_EQ(ReadJson(P("out/snapshots/maps-2.json"))["replay"]["records"], 2);
  // The snapshot resumes: the third record, fixed, continues from it.
  WriteFile(P("rest.jsonl"), R"({"t": 90, "place": "kitchen"})"
                             "\n");
  const RunResult resumed = Hsm({"map-replay", "--log", P("rest.jsonl"), "--resume",
                                 P("out/snapshots/maps-2.json"), "--out", P("resumed")});
  ASSERT_EQ(resumed.exit_code, 0) << resumed;
  EXPECT_EQ(ReadJson(P("resumed/replay.json"))["stats"]["records"], 3);
}

// The good records alone replay fine: the failures above are the third line's.
TEST_F(BadInput, TheGoodRecordsAloneReplay) {
  WriteFile(P("log.jsonl"), kGoodRecords);
  const RunResult r = Hsm({"map-replay", "--log", P("log.jsonl"), "--out", P("out"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(ReadJson(P("out/replay.json"))["stats"]["records"], 2);
}

TEST_F(BadInput, ComparedFiguresThatCannotBeReadAreDataErrorsNamingTheFile) {
  WriteFile(P("run.json"), R"({"format": "hsm.figures", "version": 1, "figures": {"a": 0.5}})");
  WriteFile(P("bad.yaml"), "figures:\n  a: {value: 0.5, better: up}\n");
  ExpectFailure(Hsm({"eval", "compare", P("bad.yaml"), P("run.json")}), 1,
                {"bad.yaml", "figures.'a'.better", "higher or lower"}, P("out"));
  WriteFile(P("replay.json"), R"({"format": "hsm.replay", "version": 1})");
  ExpectFailure(Hsm({"eval", "compare", P("run.json"), P("replay.json")}), 1,
                {"replay.json", "hsm.figures"}, P("out"));
  ExpectFailure(Hsm({"eval", "compare", P("run.json"), P("none.json")}), 2, {"none.json"}, P("out"),
                /*hsm_prefix=*/false);
  const RunResult same = Hsm({"eval", "compare", P("run.json"), P("run.json"), "--json"});
  EXPECT_EQ(same.exit_code, 0) << same;
  EXPECT_EQ(Json::parse(same.out)["counts"]["holds"], 1) << same;
}

}  // namespace
}  // namespace hsm::e2e

namespace hsm::e2e {
namespace fuzz_regressions {

// Every input a fuzzer once crashed a reader with (fuzz/regressions/<reader>/, scripts/fuzz.sh;
// a file, or for meshes a folder of them) is now a clean error through the command that reads that
// format: exit code 1, a message naming the file, no crash.
TEST(FuzzRegressions, EveryCrashingInputIsACleanError) {
  const std::filesystem::path root = SourceDir() + "/fuzz/regressions";
  ASSERT_TRUE(std::filesystem::is_directory(root));
  // Per reader: a command that reads the input, and its exit code (1 bad data, 2 bad config).
  struct Reader {
    std::vector<std::string> args;
    int exit_code;
  };
  const std::map<std::string, Reader> command = {
      {"map_file", {{"map-query"}, 1}},
      {"pcd", {{"extract", "objects"}, 1}},
      // A mesh set: a folder per input, holding a category folder with the mesh.
      {"mesh", {{"train", "objects", "--meshes"}, 1}},
      {"observation_log", {{"map-replay", "--log"}, 1}},
      {"mapping_config", {{"generate", "office", "--config"}, 2}},
      {"occupancy_map",
       {{"map-replay", "--log", SourceDir() + "/fuzz/seeds/observation_log/office.jsonl", "--map"},
        1}},
      // The model is read before the features (any file will do).
      {"skeleton_model",
       {{"classify", SourceDir() + "/README.md", "--place", "desk", "--model"}, 1}},
      // Baselines or figures compared with the shipped baselines.
      {"figures", {{"eval", "compare", SourceDir() + "/bench/baselines.yaml"}, 1}}};
  TempDir tmp;
  int inputs = 0;
  for (const auto& dir : std::filesystem::directory_iterator(root)) {
    const std::string reader = dir.path().filename().string();
    ASSERT_TRUE(command.count(reader)) << "no command reads " << reader;
    for (const auto& f : std::filesystem::directory_iterator(dir.path())) {
      std::vector<std::string> args = command.at(reader).args;
      args.push_back(f.path().string());
      args.insert(args.end(), {"--out", tmp.path() + "/out-" + std::to_string(inputs), "--quiet"});
      if (reader == "map_file") args.resize(2);  // map-query prints, writes nothing
      if (reader == "figures") args.resize(4);   // so does eval compare
      const RunResult r = RunHsm(args, tmp.path());
      EXPECT_EQ(r.exit_code, command.at(reader).exit_code) << r;
      EXPECT_NE(r.err.find(f.path().filename().string()), std::string::npos) << r;
      ++inputs;
    }
  }
  EXPECT_GE(inputs, 5);
}

}  // namespace fuzz_regressions
}  // namespace hsm::e2e
