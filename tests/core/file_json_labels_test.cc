#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/core/version.h"

namespace hsm {
namespace {

using testing::TempDir;
using testing::ThrowsWith;

// ---- Errors ---------------------------------------------------------------------------------

TEST(Where, PrefixesFileAndLine) {
  EXPECT_EQ(Where("log.jsonl", 12), "log.jsonl:12: ");
  EXPECT_EQ(Where("log.jsonl"), "log.jsonl: ");
  EXPECT_EQ(Where("log.jsonl", -1), "log.jsonl: ");
}

TEST(Errors, CarryTheirExitCodes) {
  EXPECT_EQ(DataError("x").exit_code(), 1);
  EXPECT_EQ(IoError("x").exit_code(), 1);
  EXPECT_EQ(ConfigError("x").exit_code(), 2);
  EXPECT_EQ(UsageError("x").exit_code(), 2);
}

TEST(HsmCheck, ThrowsTheConcatenatedMessage) {
  const int k = 3;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { HSM_CHECK(k == 4, ConfigError, "k is ", k, "!"); },
                                      {"k is 3!"}));
  EXPECT_NO_THROW(HSM_CHECK(k == 3, ConfigError, "unused"));
}

// ---- Files ----------------------------------------------------------------------------------

TEST(AtomicWriteFile, WritesTheContentAndLeavesNoTemporaryFile) {
  TempDir dir;
  const std::string path = dir.File("out.json");
  AtomicWriteFile(path, "first\n");
  EXPECT_EQ(ReadTextFile(path), "first\n");
  AtomicWriteFile(path, std::string("second\0with nul", 16));  // replaces, binary safe
  EXPECT_EQ(ReadTextFile(path), std::string("second\0with nul", 16));
  EXPECT_EQ(dir.List(), (std::vector<std::string>{"out.json"}));  // no out.json.tmp.<pid>
}

TEST(AtomicWriteFile, EmptyContent) {
  TempDir dir;
  AtomicWriteFile(dir.File("e"), "");
  EXPECT_TRUE(FileExists(dir.File("e")));
  EXPECT_EQ(ReadTextFile(dir.File("e")), "");
}

TEST(AtomicWriteFile, MissingFolderIsAnIoError) {
  TempDir dir;
  const std::string path = dir.File("no/such/folder/out.txt");
  EXPECT_TRUE(ThrowsWith<IoError>([&] { AtomicWriteFile(path, "x"); }, {path, "cannot write"}));
  EXPECT_TRUE(dir.List().empty());
}

TEST(AtomicFileWriter, WriteAtOverwritesWhatWasWrittenOnly) {
  TempDir dir;
  const std::string path = dir.File("h.bin");
  AtomicFileWriter w(path);
  w.Write("0000");
  w.Write(std::string(3u << 20, 'x'));  // past the writer's buffer: some of it is on disk
  w.Write("tail");
  w.WriteAt(0, "head");
  w.WriteAt((3u << 20) + 4, "TAIL");  // still in the buffer
  EXPECT_TRUE(
      ThrowsWith<IoError>([&] { w.WriteAt((3u << 20) + 6, "long"); }, {path, "not written yet"}));
  w.Close();
  const std::string got = ReadTextFile(path);
  ASSERT_EQ(got.size(), (3u << 20) + 8);
  EXPECT_EQ(got.substr(0, 4), "head");
  EXPECT_EQ(got.find_first_not_of('x', 4), (3u << 20) + 4);
  EXPECT_EQ(got.substr((3u << 20) + 4), "TAIL");
}

TEST(IsAtomicTempName, RecognisesTheWritersTemporaries) {
  long pid = 0;
  EXPECT_TRUE(IsAtomicTempName("maps.json.tmp.1234", &pid));
  EXPECT_EQ(pid, 1234);
  EXPECT_FALSE(IsAtomicTempName("maps.json", &pid));
  EXPECT_FALSE(IsAtomicTempName("maps.json.tmp.", &pid));
  EXPECT_FALSE(IsAtomicTempName("maps.json.tmp.12a", &pid));
  EXPECT_FALSE(IsAtomicTempName(".tmp.12", &pid));  // no name before it
  EXPECT_FALSE(IsAtomicTempName("x.tmp.99999999999999999999", &pid));
}

// ---- FolderLock -----------------------------------------------------------------------------

TEST(FolderLock, ASecondHolderIsRefusedNamingTheFirst) {
  TempDir dir;
  const std::string out = dir.File("out");
  {
    const FolderLock first(out, "hsm map-replay");
    EXPECT_TRUE(FileExists(JoinPath(out, FolderLock::kFileName)));
    EXPECT_TRUE(
        ThrowsWith<IoError>([&] { FolderLock second(out, "hsm simulate"); },
                            {out, "in use by another run", "pid " + std::to_string(::getpid()),
                             "hsm map-replay", "choose another --out"}));
    AtomicWriteFile(JoinPath(out, "maps.json"), "{}");
  }
  // Released: the lock file is gone, the outputs stay, and the folder can be taken again.
  EXPECT_EQ(dir.List(), (std::vector<std::string>{"out"}));
  EXPECT_FALSE(FileExists(JoinPath(out, FolderLock::kFileName)));
  EXPECT_TRUE(FileExists(JoinPath(out, "maps.json")));
  const FolderLock again(out, "hsm simulate");
}

TEST(FolderLock, AFolderItCreatedAndThatStayedEmptyIsRemoved) {
  TempDir dir;
  { const FolderLock lock(dir.File("new/out"), "hsm x"); }
  EXPECT_FALSE(FileExists(dir.File("new/out")));  // a failed run leaves no empty output folder
  EXPECT_TRUE(FileExists(dir.File("new")));       // only the folder itself
  MakeDirs(dir.File("existing"));
  { const FolderLock lock(dir.File("existing"), "hsm x"); }
  EXPECT_TRUE(FileExists(dir.File("existing")));  // a folder that was there stays
}

TEST(FolderLock, ALockFileOfAKilledRunDoesNotBlock) {
  TempDir dir;
  MakeDirs(dir.File("out"));
  // What a run killed with -9 leaves: the file, but no lock on it (the kernel dropped it).
  dir.Write("out/.hsm.lock", "pid 1, hsm simulate, since 2026-01-01T00:00:00Z\n");
  const FolderLock lock(dir.File("out"), "hsm simulate");
  EXPECT_NE(ReadTextFile(dir.File("out/.hsm.lock")).find("pid " + std::to_string(::getpid())),
            std::string::npos);
}

TEST(FolderLock, RemovesTemporariesOfDeadProcessesOnly) {
  TempDir dir;
  MakeDirs(dir.File("out/snapshots"));
  const std::string dead = ".tmp.999999999";  // above any pid_max
  const std::string mine = ".tmp." + std::to_string(::getpid());
  const std::string alive = ".tmp." + std::to_string(::getppid());
  dir.Write("out/maps.json" + dead, "partial");
  dir.Write("out/snapshots/maps-10.json" + dead, "partial");
  dir.Write("out/replay.json" + mine, "being written");
  dir.Write("out/plan.json" + alive, "being written by a live run");
  dir.Write("out/notes.tmp.txt", "not a temporary");
  { const FolderLock lock(dir.File("out"), "hsm map-replay"); }
  EXPECT_FALSE(FileExists(dir.File("out/maps.json" + dead)));
  EXPECT_FALSE(FileExists(dir.File("out/snapshots/maps-10.json" + dead)));
  EXPECT_TRUE(FileExists(dir.File("out/replay.json" + mine)));
  EXPECT_TRUE(FileExists(dir.File("out/plan.json" + alive)));
  EXPECT_TRUE(FileExists(dir.File("out/notes.tmp.txt")));
}

TEST(FolderLock, AnUnwritableFolderIsAnIoError) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permissions do not stop writes";
  TempDir dir;
  MakeDirs(dir.File("ro"));
  std::filesystem::permissions(
      dir.File("ro"), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  EXPECT_TRUE(ThrowsWith<IoError>([&] { FolderLock lock(dir.File("ro"), "hsm x"); },
                                  {dir.File("ro"), "cannot write"}));
  std::filesystem::permissions(dir.File("ro"), std::filesystem::perms::owner_all);
}

TEST(ReadTextFile, MissingFileIsAnIoError) {
  TempDir dir;
  const std::string path = dir.File("missing.txt");
  EXPECT_TRUE(ThrowsWith<IoError>([&] { ReadTextFile(path); }, {path, ": cannot open"}));
}

TEST(Paths, MakeDirsDirNameJoinPath) {
  TempDir dir;
  const std::string deep = JoinPath(dir.path(), "a/b/c");
  MakeDirs(deep);
  EXPECT_TRUE(FileExists(deep));
  MakeDirs(deep);  // exists already: fine
  EXPECT_EQ(DirName("out/report.json"), "out");
  EXPECT_EQ(DirName("report.json"), ".");
  EXPECT_EQ(JoinPath("out", "report.json"), "out/report.json");
}

// ---- JSON -----------------------------------------------------------------------------------

TEST(JsonHeader, HasFormatVersionAndHsmVersion) {
  const Json j = JsonHeader("maps", 3);
  EXPECT_EQ(j["format"], "hsm.maps");
  EXPECT_EQ(j["version"], 3);
  EXPECT_EQ(j["hsm_version"], std::string(VersionString()));
}

TEST(CheckJsonFormat, AcceptsTheRightFormatAndReturnsTheVersion) {
  Json j = JsonHeader("maps", 2);
  EXPECT_EQ(CheckJsonFormat(j, "maps", 2, "m.json"), 2);
  j["version"] = 1;
  EXPECT_EQ(CheckJsonFormat(j, "maps", 2, "m.json"), 1);
}

TEST(CheckJsonFormat, WrongFormatIsADataError) {
  const Json j = JsonHeader("timeline-report", 1);
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { CheckJsonFormat(j, "maps", 1, "r.json"); },
                            {"r.json: format is \"hsm.timeline-report\", expected \"hsm.maps\""}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] {
        CheckJsonFormat(Json{{"a", 1}}, "maps", 1, "x.json");
      },
      {"x.json: no \"format\" key (expected \"hsm.maps\")"}));
  EXPECT_TRUE(ThrowsWith<DataError>([] { CheckJsonFormat(Json::array(), "maps", 1, "y.json"); },
                                    {"y.json: no \"format\" key"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] {
        CheckJsonFormat(Json{{"format", 5}, {"version", 1}}, "maps", 1, "z.json");
      },
      {"z.json: no \"format\" key"}));
}

TEST(CheckJsonFormat, WrongVersionIsADataError) {
  Json j = JsonHeader("maps", 2);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { CheckJsonFormat(j, "maps", 1, "m.json"); },
                                    {"m.json: version 2 is not supported", "reads up to 1"}));
  j["version"] = 0;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { CheckJsonFormat(j, "maps", 1, "m.json"); },
                                    {"m.json: version 0 is not supported"}));
  j["version"] = "1";
  EXPECT_TRUE(ThrowsWith<DataError>([&] { CheckJsonFormat(j, "maps", 1, "m.json"); },
                                    {"m.json: no integer \"version\" key"}));
  j.erase("version");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { CheckJsonFormat(j, "maps", 1, "m.json"); },
                                    {"m.json: no integer \"version\" key"}));
}

TEST(JsonFiles, WriteAndReadBack) {
  TempDir dir;
  Json j = JsonHeader("test", 1);
  j["values"] = {0.1, 1e-300, 2.5};
  WriteJsonFile(dir.File("a.json"), j, true);
  WriteJsonFile(dir.File("b.json"), j, false);
  EXPECT_EQ(ReadJsonFile(dir.File("a.json")), j);
  EXPECT_EQ(ReadJsonFile(dir.File("b.json")), j);
  EXPECT_EQ(ReadJsonFile(dir.File("a.json"))["values"][0].get<double>(), 0.1);  // exact
  const std::string compact = ReadTextFile(dir.File("b.json"));
  EXPECT_EQ(compact, j.dump() + "\n");
  EXPECT_EQ(dir.List(), (std::vector<std::string>{"a.json", "b.json"}));
}

// The file is streamed as it is made; it holds exactly what dump() would give, also when the
// document is larger than every buffer, and a document that cannot be written (a string that is
// not UTF-8) leaves no file and no temporary.
TEST(JsonFiles, StreamedFilesAreTheDumpAndFailuresLeaveNothing) {
  TempDir dir;
  Json j = JsonHeader("test", 1);
  for (int i = 0; i < 40000; ++i) j["cells"][internal::Concat("place_", i)] = {i * 0.25, "✓", i};
  WriteJsonFile(dir.File("a.json"), j, true);
  WriteJsonFile(dir.File("b.json"), j, false);
  EXPECT_GT(ReadTextFile(dir.File("b.json")).size(), 1u << 20);  // past the writer's buffer
  EXPECT_EQ(ReadTextFile(dir.File("a.json")), j.dump(1) + "\n");
  EXPECT_EQ(ReadTextFile(dir.File("b.json")), j.dump() + "\n");
  j["cells"]["place_39999"] = std::string("\xff");
  EXPECT_THROW(WriteJsonFile(dir.File("c.json"), j), Json::type_error);
  EXPECT_EQ(dir.List(), (std::vector<std::string>{"a.json", "b.json"}));
}

TEST(JsonFiles, InvalidJsonIsADataErrorAndMissingAnIoError) {
  TempDir dir;
  const std::string bad = dir.Write("bad.json", "{\"a\": [1, 2}");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadJsonFile(bad); }, {bad, ": not valid JSON"}));
  EXPECT_TRUE(ThrowsWith<IoError>([&] { ReadJsonFile(dir.File("none.json")); }, {"none.json"}));
}

// ---- Label sets -----------------------------------------------------------------------------

TEST(LabelSet, OfficeContextsAreTheThesisSix) {
  const LabelSet l = LabelSet::OfficeContexts();
  EXPECT_EQ(l.size(), 6);
  EXPECT_EQ(l.names(), (std::vector<std::string>{"concentrating", "tired", "relaxed", "napping",
                                                 "social", "neutral"}));
  EXPECT_EQ(l.Index("napping"), 3);
  EXPECT_EQ(l.name(5), "neutral");
}

TEST(LabelSet, FindAndIndex) {
  const LabelSet l({"sleep", "eat", "work"});
  EXPECT_EQ(l.Find("eat"), 1);
  EXPECT_FALSE(l.Find("Eat").has_value());
  EXPECT_EQ(l.Index("work"), 2);
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { l.Index("play", "log.jsonl:4: "); },
                            {"log.jsonl:4: unknown label 'play' (labels: sleep, eat, work)"}));
  EXPECT_THROW(l.name(3), std::out_of_range);
}

TEST(LabelSet, DuplicatesAndEmptyNamesAreConfigErrors) {
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        LabelSet({"a", "b", "a"});
      },
      {"label 'a' appears twice in the label set"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { LabelSet({"a", ""}); }, {"empty label name"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { LabelSet(std::vector<std::string>{}); },
                                      {"at least one label"}));
}

TEST(LabelSet, Equality) {
  EXPECT_EQ(LabelSet({"a", "b"}), LabelSet({"a", "b"}));
  EXPECT_FALSE(LabelSet({"a", "b"}) == LabelSet({"b", "a"}));
}

}  // namespace
}  // namespace hsm

namespace hsm {
namespace path_below_test {

TEST(PathBelow, NamesFollowThePathsAsWritten) {
  EXPECT_EQ(PathBelow("data/a/b.pcd", "data"), "a/b.pcd");
  EXPECT_EQ(PathBelow("data/./a//b.pcd", "data/"), "a/b.pcd");
  EXPECT_THROW(PathBelow("other/b.pcd", "data"), DataError);
  EXPECT_THROW(PathBelow("data/../b.pcd", "data"), DataError);
  EXPECT_THROW(PathBelow("data", "data"), DataError);
}

}  // namespace path_below_test
}  // namespace hsm

namespace hsm {
namespace {

TEST(Utf8, ValidTextPassesAndTheFirstBadByteIsNamed) {
  EXPECT_TRUE(IsValidUtf8(""));
  EXPECT_TRUE(IsValidUtf8("concentrating"));
  EXPECT_TRUE(IsValidUtf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"));  // é € 😀
  size_t bad = 99;
  EXPECT_FALSE(IsValidUtf8("ab\xfe\xff", &bad));
  EXPECT_EQ(bad, 2u);
  EXPECT_FALSE(IsValidUtf8("x\xc3", &bad));  // cut short
  EXPECT_EQ(bad, 1u);
  EXPECT_FALSE(IsValidUtf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xed\xa0\x80"));      // a surrogate
  EXPECT_FALSE(IsValidUtf8("\xf4\x90\x80\x80"));  // beyond U+10FFFF
  EXPECT_FALSE(IsValidUtf8("\x80"));              // a lone continuation byte
}

}  // namespace
}  // namespace hsm
