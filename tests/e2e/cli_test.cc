// End-to-end tests of the hsm command line on its embedded data (hsm generate office): the
// subcommands' outputs, determinism (seeds, --threads) and map-replay --resume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "e2e_util.h"

namespace hsm::e2e {
namespace {

const std::vector<std::string> kOfficeLabels = {"concentrating", "tired",  "relaxed",
                                                "napping",       "social", "neutral"};

// Sum of a {label: probability} object, failing the test unless it has exactly the six labels.
double SumOverOfficeLabels(const Json& dist) {
  EXPECT_TRUE(dist.is_object()) << dist.dump();
  if (!dist.is_object()) return 0;
  EXPECT_EQ(dist.size(), kOfficeLabels.size()) << dist.dump();
  double sum = 0;
  for (const auto& name : kOfficeLabels) {
    EXPECT_TRUE(dist.contains(name)) << name << " missing in " << dist.dump();
    if (!dist.contains(name)) continue;
    const double p = dist[name].get<double>();
    EXPECT_GE(p, 0.0) << name;
    sum += p;
  }
  return sum;
}

// ---- hsm, --version, --help ----------------------------------------------------------------

using CliBasics = HsmTest;

TEST_F(CliBasics, VersionPrintsHsmAndItsVersionAndExitsZero) {
  const RunResult r = Hsm({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(StartsWith(r.out, "hsm ")) << r;
  EXPECT_GT(r.out.size(), std::string("hsm \n").size()) << r;
}

TEST_F(CliBasics, NoSubcommandIsAUsageError) {
  const RunResult r = Hsm({});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("subcommand"), std::string::npos) << r;
}

TEST_F(CliBasics, MapReplayHelpNamesTheInputsAndGivesAnExample) {
  const RunResult r = Hsm({"map-replay", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("--log"), std::string::npos) << r;
  EXPECT_NE(r.out.find("--timeline"), std::string::npos) << r;
  EXPECT_NE(r.out.find("Example"), std::string::npos) << r;
  EXPECT_NE(r.out.find("hsm map-replay --log"), std::string::npos) << r;
}

// ---- generate office -------------------------------------------------------------------------

using GenerateOffice = HsmTest;

TEST_F(GenerateOffice, OfficeWritesMapPlacesLogTimelinesAndProvenance) {
  const RunResult r =
      Hsm({"generate", "office", "--people", "2", "--days", "7", "--seed", "3", "--out", P("D")});
  ASSERT_EQ(r.exit_code, 0) << r;
  for (const char* f : {"office.yaml", "office.pgm", "places.yaml", "observations.jsonl",
                        "timelines/p0/activity.min", "timelines/p0/location.min",
                        "timelines/p0/activity.names", "timelines/p0/location.names",
                        "timelines/p1/activity.min", "effective-config.json", "VERSION"})
    EXPECT_TRUE(Exists(P("D/") + f)) << f;

  EXPECT_EQ(ReadLines(P("D/timelines/p0/activity.min")).size(), 7u * 1440u);
  EXPECT_EQ(ReadLines(P("D/timelines/p0/location.min")).size(), 7u * 1440u);
  EXPECT_TRUE(StartsWith(ReadFile(P("D/office.pgm")), "P5")) << "office.pgm is not a binary PGM";
  EXPECT_NE(ReadFile(P("D/office.yaml")).find("image: office.pgm"), std::string::npos);
  EXPECT_NE(ReadFile(P("D/places.yaml")).find("desk_0"), std::string::npos);

  // The log: a header with the six office contexts, then one record per minute.
  const std::vector<std::string> log = ReadLines(P("D/observations.jsonl"));
  ASSERT_EQ(log.size(), 1u + 7u * 1440u);
  const Json header = Json::parse(log[0]);
  EXPECT_EQ(header["format"], "hsm.observations");
  EXPECT_EQ(header["labels"], Json(kOfficeLabels));

  const Json cfg = ReadJson(P("D/effective-config.json"));
  EXPECT_EQ(cfg["format"], "hsm.effective-config");
  EXPECT_EQ(cfg["config"]["generate"]["people"], 2);
  EXPECT_EQ(cfg["config"]["generate"]["days"], 7);
  EXPECT_EQ(cfg["config"]["seed"], 3);
  // VERSION is what hsm --version prints.
  const RunResult v = Hsm({"--version"});
  ASSERT_EQ(v.exit_code, 0) << v;
  EXPECT_EQ(ReadFile(P("D/VERSION")), v.out);
}

TEST_F(GenerateOffice, SameSeedGivesTheSameLogAndAnotherSeedAnotherLog) {
  ASSERT_NO_FATAL_FAILURE(Generate("a", 2, 7, 3));
  ASSERT_NO_FATAL_FAILURE(Generate("b", 2, 7, 3));
  ASSERT_NO_FATAL_FAILURE(Generate("c", 2, 7, 4));
  const std::string a = ReadFile(P("a/observations.jsonl"));
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == ReadFile(P("b/observations.jsonl"))) << "seed 3 twice: the logs differ";
  EXPECT_FALSE(a == ReadFile(P("c/observations.jsonl"))) << "seeds 3 and 4: the logs are equal";
}

// ---- map-replay ------------------------------------------------------------------------------

using MapReplay = HsmTest;

TEST_F(MapReplay, GridModeWritesMapsSummaryPictureAndConfigDeterministically) {
  ASSERT_NO_FATAL_FAILURE(Generate("D"));
  ASSERT_NO_FATAL_FAILURE(ReplayGrid("D", "M"));
  ASSERT_NO_FATAL_FAILURE(ReplayGrid("D", "M2"));

  const Json maps = ReadJson(P("M/maps.json"));
  EXPECT_EQ(maps["format"], "hsm.maps");
  EXPECT_EQ(maps["places"]["kind"], "grid");
  EXPECT_EQ(maps["options"]["labels"], Json(kOfficeLabels));
  EXPECT_EQ(maps["replay"]["records"], 7 * 1440);

  const Json replay = ReadJson(P("M/replay.json"));
  EXPECT_EQ(replay["format"], "hsm.replay");
  EXPECT_EQ(replay["stats"]["records"], 7 * 1440);
  EXPECT_GT(replay["stats"]["fusions"].get<long long>(), 0);

  EXPECT_TRUE(StartsWith(ReadFile(P("M/maps.png")), kPngSignature)) << "maps.png is not a PNG";

  const Json cfg = ReadJson(P("M/effective-config.json"));
  EXPECT_EQ(cfg["format"], "hsm.effective-config");
  // office-demo.yaml's value, not the default 0.5.
  EXPECT_EQ(cfg["config"]["mapping"]["observation"]["nearby_radius_m"], 0.6);
  EXPECT_TRUE(Exists(P("M/VERSION")));

  EXPECT_TRUE(ReadFile(P("M/maps.json")) == ReadFile(P("M2/maps.json")))
      << "maps.json differs between --threads 1 and --threads 2";
}

TEST_F(MapReplay, NamedPlacesModeWritesNamedMapsAndNoPicture) {
  ASSERT_NO_FATAL_FAILURE(Generate("D"));
  ASSERT_NO_FATAL_FAILURE(ReplayGrid("D", "N", {"--places", P("D/places.yaml")}));
  const Json maps = ReadJson(P("N/maps.json"));
  EXPECT_EQ(maps["format"], "hsm.maps");
  ASSERT_EQ(maps["places"]["kind"], "named");
  std::vector<std::string> names;
  for (const auto& p : maps["places"]["places"]) names.push_back(p["name"]);
  EXPECT_EQ(names,
            (std::vector<std::string>{"desk_0", "desk_1", "meeting_room", "kitchen", "sofa"}));
  const Json replay = ReadJson(P("N/replay.json"));
  EXPECT_EQ(replay["stats"]["records"], 7 * 1440);
  EXPECT_LT(replay["stats"]["mean_log_evidence"].get<double>(), 0.0);
  // The defaults' model choice: every place that saw someone chose a candidate, in both files.
  int chosen = 0;
  for (const auto& [name, n] : replay["model_choice"]["places_by_chosen_model"].items())
    chosen += n.get<int>();
  EXPECT_EQ(chosen, static_cast<int>(maps["model_choice"]["cells"].size()));
  EXPECT_GE(chosen, 1);
  for (const auto& [place, cell] : maps["model_choice"]["cells"].items()) {
    EXPECT_EQ(cell["weights"].size(), 6u) << place;
    EXPECT_EQ(cell["states"].size(), 6u) << place;
  }
  EXPECT_TRUE(Exists(P("N/effective-config.json")));
  EXPECT_FALSE(Exists(P("N/maps.png"))) << "a named-places replay drew a grid picture";
}

// Splits a log after `records` records; both parts start with the header line.
void SplitLog(const std::string& log, size_t records, const std::string& a, const std::string& b) {
  const std::vector<std::string> lines = ReadLines(log);
  ASSERT_GT(lines.size(), records + 1);
  std::string pa = lines[0] + "\n", pb = lines[0] + "\n";
  for (size_t i = 1; i < lines.size(); ++i) (i <= records ? pa : pb) += lines[i] + "\n";
  WriteFile(a, pa);
  WriteFile(b, pb);
}

TEST_F(MapReplay, ResumingTheSecondHalfOfALogGivesTheMapsOfOneReplay) {
  ASSERT_NO_FATAL_FAILURE(Generate("D"));
  const std::vector<std::string> cells = {"--cell-size", "1.0"};
  ASSERT_NO_FATAL_FAILURE(ReplayGrid("D", "whole", cells));
  // Record 5000 (minute 4999) ends in the middle of a 15-minute historical slot.
  ASSERT_NO_FATAL_FAILURE(SplitLog(P("D/observations.jsonl"), 5000, P("a.jsonl"), P("b.jsonl")));
  RunResult r =
      Hsm({"map-replay", "--log", P("a.jsonl"), "--map", P("D/office.yaml"), "--cell-size", "1.0",
           "--config", SourceDir() + "/configs/office-demo.yaml", "--out", P("A"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(ReadJson(P("A/replay.json"))["stats"]["records"], 5000);
  r = Hsm({"map-replay", "--log", P("b.jsonl"), "--resume", P("A/maps.json"), "--out", P("C"),
           "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(ReadFile(P("C/maps.json")) == ReadFile(P("whole/maps.json")))
      << "resumed maps.json differs from the one-replay maps.json";
  EXPECT_TRUE(ReadFile(P("C/replay.json")) == ReadFile(P("whole/replay.json")))
      << "resumed replay.json differs from the one-replay replay.json";
  EXPECT_TRUE(StartsWith(ReadFile(P("C/maps.png")), kPngSignature))
      << "the resumed grid replay drew no picture";
}

TEST_F(MapReplay, ResumeWithRecordsOlderThanTheMapIsADataErrorNamingTheLine) {
  ASSERT_NO_FATAL_FAILURE(Generate("D"));
  ASSERT_NO_FATAL_FAILURE(SplitLog(P("D/observations.jsonl"), 100, P("a.jsonl"), P("b.jsonl")));
  RunResult r = Hsm({"map-replay", "--log", P("a.jsonl"), "--map", P("D/office.yaml"), "--places",
                     P("D/places.yaml"), "--out", P("A"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  // The replay of part A again: its first record (line 2, t = 0) is older than the map's last.
  r = Hsm({"map-replay", "--log", P("a.jsonl"), "--resume", P("A/maps.json"), "--out", P("C")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("hsm: error: " + P("a.jsonl") + ":2: "), std::string::npos) << r;
  EXPECT_NE(r.err.find("goes backwards"), std::string::npos) << r;
  EXPECT_FALSE(Exists(P("C"))) << r;
}

TEST_F(MapReplay, ResumeWithConfigIsAUsageError) {
  ASSERT_NO_FATAL_FAILURE(Generate("D"));
  ASSERT_NO_FATAL_FAILURE(ReplayGrid("D", "N", {"--places", P("D/places.yaml")}));
  const RunResult r =
      Hsm({"map-replay", "--log", P("D/observations.jsonl"), "--resume", P("N/maps.json"),
           "--config", SourceDir() + "/configs/mapping.yaml", "--out", P("C")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("hsm: error: --resume"), std::string::npos) << r;
  EXPECT_NE(r.err.find("--config"), std::string::npos) << r;
  EXPECT_FALSE(Exists(P("C"))) << r;
}

// ---- map-query -------------------------------------------------------------------------------

class MapQuery : public HsmTest {
 protected:
  void SetUp() override {
    ASSERT_NO_FATAL_FAILURE(Generate("D"));
    ASSERT_NO_FATAL_FAILURE(ReplayGrid("D", "N", {"--places", P("D/places.yaml")}));
  }
};

TEST_F(MapQuery, JsonDistributionOfAPlaceSumsToOne) {
  const RunResult r =
      Hsm({"map-query", P("N/maps.json"), "--place", "desk_0", "--time", "day 7 10:30", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json j = Json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r;
  EXPECT_EQ(j["format"], "hsm.query");
  EXPECT_EQ(j["t"], 7 * 86400 + 10 * 3600 + 30 * 60);
  ASSERT_EQ(j["results"].size(), 1u) << r;
  const Json& res = j["results"][0];
  EXPECT_EQ(res["place"], "desk_0");
  ASSERT_EQ(res["information"], true) << r;
  EXPECT_NEAR(SumOverOfficeLabels(res["distribution"]), 1.0, 1e-9) << r;
  EXPECT_FALSE(res.contains("prediction")) << r;
}

TEST_F(MapQuery, StepsGivesThatManyPredictions) {
  const RunResult r = Hsm({"map-query", P("N/maps.json"), "--place", "desk_0", "--time",
                           "day 7 10:30", "--steps", "2", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json j = Json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r;
  ASSERT_EQ(j["results"].size(), 1u) << r;
  const Json& pred = j["results"][0]["prediction"];
  ASSERT_EQ(pred.size(), 2u) << r;
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(pred[i]["step"], i + 1);
    EXPECT_NEAR(SumOverOfficeLabels(pred[i]["distribution"]), 1.0, 1e-9) << r;
  }
}

TEST_F(MapQuery, UnknownPlaceIsAUsageErrorNamingIt) {
  const RunResult r = Hsm({"map-query", P("N/maps.json"), "--place", "attic", "--json"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("hsm: error: --place 'attic'"), std::string::npos) << r;
  EXPECT_NE(r.err.find(P("N/maps.json")), std::string::npos) << r;
  EXPECT_TRUE(r.out.empty()) << r;
}

TEST_F(MapQuery, BadTimeIsAUsageError) {
  const RunResult r =
      Hsm({"map-query", P("N/maps.json"), "--place", "desk_0", "--time", "tomorrow"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("hsm: error: --time 'tomorrow'"), std::string::npos) << r;
  EXPECT_TRUE(r.out.empty()) << r;
}

// 'HH:MM' with 75 minutes is no clock time; it must not silently become 11:15.
TEST_F(MapQuery, ClockTimeWithMinutesOver59IsAUsageError) {
  const RunResult r =
      Hsm({"map-query", P("N/maps.json"), "--place", "desk_0", "--time", "day 7 10:75", "--json"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("hsm: error: --time 'day 7 10:75'"), std::string::npos) << r;
}

TEST_F(MapQuery, PngDrawsTheGridMap) {
  ASSERT_NO_FATAL_FAILURE(ReplayGrid("D", "G", {"--cell-size", "1.0"}));
  const RunResult r = Hsm(
      {"map-query", P("G/maps.json"), "--time", "day 6 10:00", "--json", "--png", P("out.png")});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(StartsWith(ReadFile(P("out.png")), kPngSignature)) << "out.png is not a PNG";
}

// ---- eval timeline ---------------------------------------------------------------------------

using EvalTimeline = HsmTest;

TEST_F(EvalTimeline, ReportsAreCompleteAndIndependentOfThreads) {
  ASSERT_NO_FATAL_FAILURE(Generate("D"));
  for (const char* threads : {"1", "2"}) {
    const RunResult r =
        Hsm({"eval", "timeline", P("D/timelines/p0"), "--classifiers", "0.8", "--variants",
             "none,T", "--threads", threads, "--out", P(std::string("E") + threads), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r;
  }
  const Json rep = ReadJson(P("E1/timeline-report.json"));
  EXPECT_EQ(rep["format"], "hsm.timeline-report");
  EXPECT_EQ(rep["days"], 7);
  ASSERT_EQ(rep["results"].size(), 2u) << rep.dump(1);
  EXPECT_EQ(rep["results"][0]["variant"], "none");
  EXPECT_EQ(rep["results"][1]["variant"], "T");
  for (const auto& res : rep["results"]) {
    EXPECT_EQ(res["classifier"], "0.8");
    EXPECT_GT(res["scored"].get<long long>(), 0);
  }
  // Without any map the recognition is the classifier's: accuracy 0.8.
  EXPECT_NEAR(rep["results"][0]["pooled_accuracy"].get<double>(), 0.8, 0.03);
  EXPECT_NE(ReadFile(P("E1/timeline-report.md")).find("none"), std::string::npos);
  EXPECT_EQ(ReadJson(P("E1/timing.json"))["format"], "hsm.timing");

  EXPECT_TRUE(ReadFile(P("E1/timeline-report.json")) == ReadFile(P("E2/timeline-report.json")))
      << "timeline-report.json differs between --threads 1 and 2";
  EXPECT_TRUE(ReadFile(P("E1/timeline-report.md")) == ReadFile(P("E2/timeline-report.md")))
      << "timeline-report.md differs between --threads 1 and 2";
}

// Every variant of the default run can be selected by its name with --variants (a name with a
// comma could not: the list is comma-separated).
TEST_F(EvalTimeline, EveryVariantCanBeSelectedByName) {
  ASSERT_NO_FATAL_FAILURE(Generate("D"));
  RunResult r = Hsm({"eval", "timeline", P("D/timelines/p0"), "--classifiers", "0.8", "--out",
                     P("all"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json all = ReadJson(P("all/timeline-report.json"));
  std::string names;
  for (const auto& res : all["results"]) {
    const std::string name = res["variant"];
    EXPECT_EQ(name.find(','), std::string::npos) << "variant '" << name << "' has a comma";
    names += (names.empty() ? "" : ",") + name;
  }
  EXPECT_GE(all["results"].size(), 10u);
  r = Hsm({"eval", "timeline", P("D/timelines/p0"), "--classifiers", "0.8", "--variants", names,
           "--out", P("named"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(ReadFile(P("all/timeline-report.json")) == ReadFile(P("named/timeline-report.json")))
      << "--variants " << names << " gives another report than the default";
}

// The defaults choose among three candidates: "auto" and each candidate alone are rows, the
// report names the model every place chose, and without candidates "auto" is the single model.
TEST_F(EvalTimeline, ModelChoiceRowsAndTheChosenModelPerPlace) {
  ASSERT_NO_FATAL_FAILURE(Generate("D"));
  RunResult r =
      Hsm({"eval", "timeline", P("D/timelines/p0"), "--classifiers", "0.8,matrix", "--variants",
           "auto,candidate stay x1,candidate stay x100,dirichlet day+week+T-prior", "--out", P("E"),
           "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json rep = ReadJson(P("E/timeline-report.json"));
  ASSERT_EQ(rep["results"].size(), 8u);
  std::map<std::string, const Json*> by;
  for (const auto& res : rep["results"])
    by[res["variant"].get<std::string>() + "/" + res["classifier"].get<std::string>()] = &res;
  for (const char* c : {"0.8", "matrix"}) {
    const Json& a = *by.at(std::string("auto/") + c);
    ASSERT_TRUE(a["model_choice"].is_object()) << a.dump();
    EXPECT_EQ(a["model_choice"]["candidates"],
              Json(std::vector<std::string>{"stay x1", "stay x10", "stay x100", "spectral x1",
                                            "spectral x10", "spectral x100"}));
    EXPECT_GE(a["model_choice"]["cells"].size(), 1u);
    EXPECT_LT(a["log_evidence"].get<double>(), 0.0);
    // The first candidate alone is hsm's single model.
    EXPECT_EQ((*by.at(std::string("candidate stay x1/") + c))["correct"],
              (*by.at(std::string("dirichlet day+week+T-prior/") + c))["correct"]);
    EXPECT_TRUE(by.at(std::string("candidate stay x1/") + c)->at("model_choice").is_null());
  }
  // The generated timeline carries its classifier (diagonal 0.7) as confusion.matrix.
  EXPECT_NEAR(by.at("candidate stay x1/matrix")->at("pooled_accuracy").get<double>(), 0.9, 0.1);
  const std::string md = ReadFile(P("E/timeline-report.md"));
  EXPECT_NE(md.find("Model chosen per place by `auto`"), std::string::npos) << md;
  EXPECT_TRUE(md.find("| desk_0 | stay x") != std::string::npos ||
              md.find("| desk_0 | spectral x") != std::string::npos)
      << md;

  // Without candidates, the one model uses every listed periodicity.
  WriteFile(P("one.yaml"),
            "mapping:\n  model_choice: {candidates: []}\n"
            "  periodicities: [{name: day}, {name: week, period_s: 604800}]\n");
  r = Hsm({"eval", "timeline", P("D/timelines/p0"), "--classifiers", "0.8", "--config",
           P("one.yaml"), "--out", P("one"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json one = ReadJson(P("one/timeline-report.json"));
  EXPECT_EQ(one["results"].size(), 11u);  // the fixed variants and auto; no candidates
  for (const auto& res : one["results"])
    if (res["variant"] == "auto") {
      EXPECT_TRUE(res["model_choice"].is_null());
      EXPECT_EQ(res["correct"], (*by.at("dirichlet day+week+T-prior/0.8"))["correct"]);
    }
  r = Hsm({"eval", "timeline", P("D/timelines/p0"), "--classifiers", "0.8", "--config",
           P("one.yaml"), "--variants", "candidate stay x10", "--out", P("none"), "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("unknown variant 'candidate stay x10'"), std::string::npos) << r;
}

TEST_F(EvalTimeline, UnknownVariantIsAUsageErrorNamingIt) {
  ASSERT_NO_FATAL_FAILURE(Generate("D"));
  const RunResult r = Hsm({"eval", "timeline", P("D/timelines/p0"), "--classifiers", "0.8",
                           "--variants", "none,weekly", "--out", P("E")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("hsm: error: --variants: unknown variant 'weekly'"), std::string::npos) << r;
  EXPECT_FALSE(Exists(P("E"))) << r;
}

TEST_F(EvalTimeline, MatrixClassifierWithAMappingIsAUsageError) {
  ASSERT_NO_FATAL_FAILURE(Generate("D"));
  // A valid mapping of the generated timeline's labels (None + the six contexts) onto themselves.
  std::string yaml =
      "format: hsm.label-mapping\nversion: 1\n"
      "labels: [concentrating, tired, relaxed, napping, social, neutral]\nmap:\n  None: null\n";
  for (const auto& l : kOfficeLabels) yaml += "  " + l + ": " + l + "\n";
  WriteFile(P("identity.yaml"), yaml);
  const RunResult r = Hsm({"eval", "timeline", P("D/timelines/p0"), "--classifiers", "matrix",
                           "--mapping", P("identity.yaml"), "--variants", "none", "--out", P("E")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("hsm: error: --classifiers matrix"), std::string::npos) << r;
  EXPECT_NE(r.err.find("--mapping"), std::string::npos) << r;
  EXPECT_FALSE(Exists(P("E"))) << r;
}

}  // namespace
}  // namespace hsm::e2e

namespace hsm::e2e {
namespace {

// Binary maps: map-replay --map-format binary writes maps.hsmb, which map-query reads to the same
// answer as maps.json, --resume continues, map-merge converts back byte for byte; a damaged file
// is exit code 1 naming it, nothing written.
TEST_F(MapQuery, BinaryMapsAnswerAsJsonDoAndDamageIsAnError) {
  ASSERT_NO_FATAL_FAILURE(
      ReplayGrid("D", "B", {"--places", P("D/places.yaml"), "--map-format", "binary"}));
  ASSERT_TRUE(Exists(P("B/maps.hsmb")));
  EXPECT_FALSE(Exists(P("B/maps.json")));
  // On five places the spectral map's sums, which do not compress, weigh most (7.7x); on the
  // demo's grid, 45x (bench/map_format.sh measures it).
  EXPECT_LT(std::filesystem::file_size(P("B/maps.hsmb")) * 5,
            std::filesystem::file_size(P("N/maps.json")));
  const std::vector<std::string> q = {"--place", "desk_0", "--time", "day 7 10:30", "--json"};
  std::vector<std::string> a = {"map-query", P("N/maps.json")}, b = {"map-query", P("B/maps.hsmb")};
  a.insert(a.end(), q.begin(), q.end());
  b.insert(b.end(), q.begin(), q.end());
  const RunResult ra = Hsm(a), rb = Hsm(b);
  ASSERT_EQ(ra.exit_code, 0) << ra;
  ASSERT_EQ(rb.exit_code, 0) << rb;
  EXPECT_EQ(Json::parse(ra.out)["results"], Json::parse(rb.out)["results"]);
  const RunResult c = Hsm({"map-merge", P("B/maps.hsmb"), "--out", P("C"), "--quiet"});
  ASSERT_EQ(c.exit_code, 0) << c;
  EXPECT_EQ(ReadFile(P("C/maps.json")), ReadFile(P("N/maps.json")));
  // Half the log into a binary map, resumed from it with the other half: the maps of the whole.
  ASSERT_NO_FATAL_FAILURE(SplitLog(P("D/observations.jsonl"), 2000, P("h1.jsonl"), P("h2.jsonl")));
  const RunResult half =
      Hsm({"map-replay", "--log", P("h1.jsonl"), "--map", P("D/office.yaml"), "--places",
           P("D/places.yaml"), "--config", SourceDir() + "/configs/office-demo.yaml",
           "--map-format", "binary", "--out", P("H"), "--quiet"});
  ASSERT_EQ(half.exit_code, 0) << half;
  const RunResult resumed = Hsm({"map-replay", "--log", P("h2.jsonl"), "--resume", P("H/maps.hsmb"),
                                 "--out", P("R"), "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed;
  const Json whole = ReadJson(P("N/maps.json")), parts = ReadJson(P("R/maps.json"));
  EXPECT_EQ(parts["historical"], whole["historical"]);
  EXPECT_EQ(parts["instant"], whole["instant"]);
  const std::string bytes = ReadFile(P("B/maps.hsmb"));
  WriteFile(P("cut.hsmb"), bytes.substr(0, bytes.size() / 2));
  const RunResult cut = Hsm({"map-query", P("cut.hsmb"), "--json"});
  EXPECT_EQ(cut.exit_code, 1) << cut;
  EXPECT_NE(cut.err.find("cut.hsmb: cut short"), std::string::npos) << cut;
  const RunResult merged = Hsm({"map-merge", P("cut.hsmb"), "--out", P("M2")});
  EXPECT_EQ(merged.exit_code, 1) << merged;
  EXPECT_FALSE(Exists(P("M2"))) << merged;
}

// ---- map-merge -------------------------------------------------------------------------------

class MapMerge : public HsmTest {
 protected:
  // Two "robots": the first 2000 records and the rest of one patrol log, replayed separately.
  void SetUp() override {
    ASSERT_NO_FATAL_FAILURE(Generate("D"));
    ASSERT_NO_FATAL_FAILURE(
        SplitLog(P("D/observations.jsonl"), 2000, P("r1.jsonl"), P("r2.jsonl")));
    for (const char* robot : {"r1", "r2"}) {
      const RunResult r =
          Hsm({"map-replay", "--log", P(std::string(robot) + ".jsonl"), "--map", P("D/office.yaml"),
               "--places", P("D/places.yaml"), "--config",
               SourceDir() + "/configs/office-demo.yaml", "--out", P(robot), "--quiet"});
      ASSERT_EQ(r.exit_code, 0) << r;
    }
  }
};

TEST_F(MapMerge, CountsAddAndEachCellKeepsItsLatestEstimate) {
  const RunResult r = Hsm({"map-merge", P("r1/maps.json"), P("r2/maps.json"), "--out", P("M")});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json m = ReadJson(P("M/maps.json")), a = ReadJson(P("r1/maps.json")),
             b = ReadJson(P("r2/maps.json"));
  EXPECT_EQ(m["format"], "hsm.maps");
  EXPECT_EQ(m["replay"]["records"],
            a["replay"]["records"].get<long long>() + b["replay"]["records"].get<long long>());
  // The second robot saw every place later than the first: its instant estimates win.
  for (const auto& [cell, v] : b["instant"]["cells"].items())
    EXPECT_EQ(m["instant"]["cells"][cell], v) << cell;
  // Dirichlet counts of a slot both robots learnt add up (day map of the first place, the slot
  // of a time both saw: day 0 of r1 and day 1+ of r2 share the day slots).
  const auto &ma = a["historical"][0]["cells"], mb = b["historical"][0]["cells"];
  const auto& mm = m["historical"][0]["cells"];
  // Slot visits still pending at the end of a replay are committed by the merge, so those slots
  // hold more than the two files' committed counts: leave them out.
  auto pending = [](const Json& maps, const std::string& cell, const std::string& slot) {
    for (const auto& p : maps["historical"][0]["pending"])
      if (p["cell"] == cell && std::to_string(p["slot"].get<int>()) == slot) return true;
    return false;
  };
  int checked = 0;
  for (const auto& [cell, slots] : ma.items()) {
    if (!mb.contains(cell)) continue;
    for (const auto& [slot, va] : slots.items()) {
      if (!mb[cell].contains(slot) || pending(a, cell, slot) || pending(b, cell, slot)) continue;
      for (size_t e = 0; e < va.size(); ++e)
        EXPECT_NEAR(mm[cell][slot][e].get<double>(),
                    va[e].get<double>() + mb[cell][slot][e].get<double>(), 1e-4);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

TEST_F(MapMerge, MapsWithDifferentOptionsAreRefused) {
  const RunResult other =
      Hsm({"map-replay", "--log", P("r2.jsonl"), "--map", P("D/office.yaml"), "--places",
           P("D/places.yaml"), "--out", P("r2-defaults"), "--quiet"});
  ASSERT_EQ(other.exit_code, 0) << other;
  const RunResult r =
      Hsm({"map-merge", P("r1/maps.json"), P("r2-defaults/maps.json"), "--out", P("M")});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("options differ"), std::string::npos) << r;
  EXPECT_FALSE(Exists(P("M")));
}

}  // namespace
}  // namespace hsm::e2e

namespace hsm::e2e {
namespace {

// ---- review fixes: pending slot visits, timeline resume, data labels -------------------------

TEST_F(HsmTest, MapQuerySeesTheLastSlotVisitAsHistoryOnALaterDay) {
  std::string log;
  for (int m = 0; m < 10; ++m)
    log +=
        R"({"t": )" + std::to_string(36000 + 60 * m) +
        R"(, "place": "kitchen", "evidence": [{"source": "S", "dist": [0.05, 0.05, 0.05, 0.05, 0.75, 0.05]}]})" +
        "\n";
  WriteFile(P("q.jsonl"), log);
  RunResult r = Hsm({"map-replay", "--log", P("q.jsonl"), "--out", P("Q"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  r = Hsm({"map-query", P("Q/maps.json"), "--place", "kitchen", "--time", "day 1 10:05", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json j = Json::parse(r.out);
  const Json& res = j["results"][0];
  EXPECT_TRUE(res["historical_priors"].contains("day 10:00")) << r.out;
  EXPECT_EQ(res["most_likely"], "social") << r.out;
}

TEST_F(HsmTest, TimelineReplayResumesFromItsSnapshotExactly) {
  ASSERT_NO_FATAL_FAILURE(Generate("D"));
  const std::string tl = P("D/timelines/p0");
  RunResult r =
      Hsm({"map-replay", "--timeline", tl, "--snapshot-every", "1000", "--out", P("A"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  ASSERT_TRUE(Exists(P("A/snapshots/maps-1000.json")));
  r = Hsm({"map-replay", "--timeline", tl, "--resume", P("A/snapshots/maps-1000.json"), "--out",
           P("B"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(ReadFile(P("B/maps.json")), ReadFile(P("A/maps.json")));
}

TEST_F(HsmTest, OfficeConfigOnADatasetsOwnLabelsIsAConfigError) {
  // A timeline whose labels are not the office contexts: the demo config's empty_cell names
  // "neutral", which this dataset does not have.
  std::string act, loc;
  for (int m = 0; m < 1440; ++m) {
    act += m < 600 ? "1\n" : "2\n";
    loc += "1\n";
  }
  std::filesystem::create_directories(P("T"));
  WriteFile(P("T/activity.min"), act);
  WriteFile(P("T/location.min"), loc);
  WriteFile(P("T/activity.names"), "None\nwork\nrest\n");
  WriteFile(P("T/location.names"), "office\n");
  RunResult r = Hsm({"map-replay", "--timeline", P("T"), "--out", P("ok"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  r = Hsm({"map-replay", "--timeline", P("T"), "--config",
           SourceDir() + "/configs/office-demo.yaml", "--out", P("X")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("office-demo.yaml"), std::string::npos) << r;
  EXPECT_NE(r.err.find("empty_cell.neutral"), std::string::npos) << r;
  EXPECT_FALSE(Exists(P("X")));
}

}  // namespace
}  // namespace hsm::e2e

namespace hsm::e2e {
namespace {

TEST_F(HsmTest, GenerateReadsItsConfigSectionAndFlagsWin) {
  WriteFile(P("g.yaml"), "generate:\n  people: 3\n  days: 5\n");
  RunResult r = Hsm(
      {"generate", "office", "--config", P("g.yaml"), "--days", "2", "--out", P("G"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json cfg = ReadJson(P("G/effective-config.json"))["config"]["generate"];
  EXPECT_EQ(cfg["people"], 3);
  EXPECT_EQ(cfg["days"], 2);
  EXPECT_EQ(ReadLines(P("G/timelines/p2/activity.min")).size(), 2u * 1440);
  EXPECT_FALSE(Exists(P("G/timelines/p3")));
  WriteFile(P("bad.yaml"), "generate:\n  peple: 3\n");
  r = Hsm({"generate", "office", "--config", P("bad.yaml"), "--out", P("B")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("generate.peple"), std::string::npos) << r;
  EXPECT_FALSE(Exists(P("B")));
}

}  // namespace
}  // namespace hsm::e2e

namespace hsm::e2e {
namespace {

// Rhythms planted into the generated office (3.5 days in the meeting room, 8-hour shifts on
// the sofa) are found by a spectral map: replay.json's data-set peaks and map-query's per-place
// peaks name them within 2 %.
TEST_F(HsmTest, SpectralMapsFindPlantedRhythms) {
  WriteFile(P("g.yaml"),
            "generate:\n  rhythms:\n"
            "    - {period_h: 84, place: meeting_room, context: social, otherwise: concentrating}\n"
            "    - {period_h: 8, place: sofa, context: napping, otherwise: relaxed}\n");
  RunResult r = Hsm({"generate", "office", "--config", P("g.yaml"), "--people", "2", "--days", "28",
                     "--out", P("D"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(ReadJson(P("D/effective-config.json"))["config"]["generate"]["rhythms"].size(), 2u);
  EXPECT_TRUE(Exists(P("D/timelines/r1/activity.min")));
  WriteFile(P("m.yaml"),
            "mapping:\n  periodicities:\n    - {name: day}\n"
            "    - {name: rhythms, kind: spectral, max_components: 3}\n");
  r = Hsm({"map-replay", "--log", P("D/observations.jsonl"), "--map", P("D/office.yaml"),
           "--places", P("D/places.yaml"), "--config", P("m.yaml"), "--out", P("R"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json hist = ReadJson(P("R/replay.json"))["historical"];
  ASSERT_EQ(hist.size(), 2u);
  ASSERT_EQ(hist[1]["periodicity"], "rhythms");
  const Json& peaks = hist[1]["periods"];
  ASSERT_GE(peaks.size(), 2u);
  std::vector<double> top = {peaks[0]["period_h"], peaks[1]["period_h"]};
  std::sort(top.begin(), top.end());
  EXPECT_NEAR(top[0], 8, 0.16) << peaks.dump();
  EXPECT_NEAR(top[1], 84, 1.68) << peaks.dump();
  r = Hsm({"map-query", P("R/maps.json"), "--place", "meeting_room", "--place", "sofa", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const Json q = Json::parse(r.out);
  ASSERT_EQ(q["results"].size(), 2u);
  const double want[] = {84, 8};
  for (int i = 0; i < 2; ++i) {
    const Json& rh = q["results"][i]["rhythms"]["rhythms"];
    EXPECT_GE(rh["components"].get<int>(), 1) << rh.dump();
    EXPECT_NEAR(rh["periods"][0]["period_h"].get<double>(), want[i], 0.02 * want[i]) << rh.dump();
    EXPECT_TRUE(q["results"][i]["historical_priors"].contains("rhythms"));
  }
  // A spectral key on a slot map is a config error.
  WriteFile(P("bad.yaml"), "mapping:\n  periodicities:\n    - {name: day, max_components: 3}\n");
  r = Hsm({"map-replay", "--log", P("D/observations.jsonl"), "--places", P("D/places.yaml"),
           "--map", P("D/office.yaml"), "--config", P("bad.yaml"), "--out", P("B")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("max_components"), std::string::npos) << r;
}

}  // namespace
}  // namespace hsm::e2e
