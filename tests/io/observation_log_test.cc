#include "hsm/io/observation_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/labels.h"

namespace hsm::io {
namespace {

using testing::TempDir;
using testing::ThrowsWith;

const LabelSet kLabels({"a", "b", "c"});

std::vector<Observation> Read(const std::string& path, ObservationLogOptions options = {}) {
  return ReadObservationLog(path, kLabels, options);
}

TEST(ObservationLogReader, ReadsPlaceAndPoseRecords) {
  TempDir dir;
  const std::string p = dir.Write(
      "log.jsonl",
      "{\"format\": \"hsm.observations\", \"version\": 1, \"labels\": [\"a\", \"b\", \"c\"]}\n"
      "\n"
      "{\"t\": 60, \"robot\": \"r1\", \"place\": \"Kitchen\", \"evidence\": [{\"source\": \"S\", "
      "\"dist\": [0.2, 0.3, 0.5]}, {\"source\": \"H\", \"value\": 0.42}], \"truth\": \"b\"}\n"
      "   \r\n"
      "{\"t\": 61.5, \"pose\": {\"x\": 1, \"y\": 2.5, \"theta\": -0.5}, \"fov\": {\"angle\": 1.2, "
      "\"range\": 4}, \"people\": [{\"id\": \"p3\", \"x\": 2.5, \"y\": 2.2, \"theta\": 3.1, "
      "\"evidence\": [{\"source\": \"S\", \"dist\": [0, 0.9995, 0], \"value\": 1}], \"truth\": "
      "\"c\"}, {\"x\": 0, \"y\": 0}]}\r\n"
      "{\"t\": 61.5, \"place\": \"3,4\"}");
  ObservationLogReader reader(p, kLabels);
  Observation o;
  ASSERT_TRUE(reader.Next(&o));
  ASSERT_TRUE(reader.header_labels().has_value());
  EXPECT_EQ(*reader.header_labels(), kLabels.names());
  EXPECT_EQ(o.line, 3);
  EXPECT_EQ(o.t, 60.0);
  EXPECT_EQ(o.robot, "r1");
  EXPECT_EQ(o.place, "Kitchen");
  EXPECT_FALSE(o.pose.has_value());
  ASSERT_EQ(o.evidence.size(), 2u);
  EXPECT_EQ(o.evidence[0].source, "S");
  EXPECT_EQ(o.evidence[0].dist, (Distribution{0.2, 0.3, 0.5}));
  EXPECT_FALSE(o.evidence[0].value.has_value());
  EXPECT_EQ(o.evidence[1].source, "H");
  EXPECT_FALSE(o.evidence[1].dist.has_value());
  EXPECT_EQ(o.evidence[1].value, 0.42);
  EXPECT_EQ(o.truth, "b");

  ASSERT_TRUE(reader.Next(&o));
  EXPECT_EQ(o.line, 5);
  EXPECT_EQ(o.t, 61.5);
  EXPECT_EQ(o.robot, "");
  EXPECT_FALSE(o.place.has_value());
  ASSERT_TRUE(o.pose.has_value());
  EXPECT_EQ(o.pose->x, 1.0);
  EXPECT_EQ(o.pose->y, 2.5);
  EXPECT_EQ(o.pose->theta, -0.5);
  EXPECT_EQ(o.fov_rad, 1.2);
  EXPECT_EQ(o.range_m, 4.0);
  EXPECT_TRUE(o.evidence.empty());
  EXPECT_FALSE(o.truth.has_value());
  ASSERT_EQ(o.people.size(), 2u);
  EXPECT_EQ(o.people[0].id, "p3");
  EXPECT_EQ(o.people[0].x, 2.5);
  EXPECT_EQ(o.people[0].theta, 3.1);
  ASSERT_EQ(o.people[0].evidence.size(), 1u);
  ASSERT_TRUE(o.people[0].evidence[0].dist.has_value());
  EXPECT_EQ(o.people[0].evidence[0].dist->at(0), 0.0);
  EXPECT_NEAR(o.people[0].evidence[0].dist->at(1), 1.0, 1e-15);  // renormalised
  EXPECT_EQ(o.people[0].evidence[0].value, 1.0);
  EXPECT_EQ(o.people[0].truth, "c");
  EXPECT_EQ(o.people[1].id, "");
  EXPECT_FALSE(o.people[1].theta.has_value());
  EXPECT_TRUE(o.people[1].evidence.empty());

  ASSERT_TRUE(reader.Next(&o));  // equal timestamps are fine; no final newline
  EXPECT_EQ(o.place, "3,4");
  EXPECT_EQ(o.line, 6);
  EXPECT_FALSE(reader.Next(&o));
  EXPECT_FALSE(reader.Next(&o));
}

TEST(ObservationLogReader, HeaderIsOptionalAndMayOmitLabels) {
  TempDir dir;
  EXPECT_EQ(Read(dir.Write("a.jsonl", "{\"t\": 1, \"place\": \"K\"}\n")).size(), 1u);
  EXPECT_EQ(Read(dir.Write("b.jsonl", "")).size(), 0u);
  ObservationLogReader r(
      dir.Write("c.jsonl", "{\"format\": \"hsm.observations\", \"version\": 1}\n"), kLabels);
  Observation o;
  EXPECT_FALSE(r.Next(&o));
  EXPECT_FALSE(r.header_labels().has_value());
}

TEST(ObservationLogReader, Errors) {
  TempDir dir;
  const std::string ok = "{\"t\": 1, \"place\": \"K\"}\n";
  struct Case {
    std::string line2;  // the bad second line
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases = {
      {R"({"t": 2, "place": "K", "evidence": [{"source": "S", "dist": [-0.1, 0.6, 0.5]}]})",
       {"evidence[0].dist", "-0.1"}},
      {R"({"t": 2, "place": "K", "evidence": [{"source": "S", "dist": [0.2, 0.5, 0.5]}]})",
       {"evidence[0].dist", "sum to 1.2"}},
      {R"({"t": 2, "place": "K", "evidence": [{"source": "S", "dist": [0.5, 0.5]}]})",
       {"evidence[0].dist", "2 values, expected 3"}},
      {R"({"t": 2, "place": "K", "evidence": [{"source": "S", "dist": [0.5, 0.5, "x"]}]})",
       {"evidence[0].dist", "number"}},
      {R"({"t": 2, "place": "K", "evidence": [{"source": "", "value": 1}]})",
       {"evidence[0].source", "empty"}},
      {R"({"t": 2, "place": "K", "evidence": [{"source": "S"}]})", {"evidence[0]", "dist"}},
      {R"({"t": 2, "place": "K", "evidence": [{"dist": [1, 0, 0]}]})", {"'source'"}},
      {R"({"t": 2, "place": "K", "evidence": {"source": "S"}})", {"evidence", "array"}},
      {R"({"t": 0.5, "place": "K"})", {"t = 0.5", "backwards", "line 1"}},
      {R"({"t": 2, "place": "K", "colour": "red"})", {"unknown key 'colour'"}},
      {R"({"t": 2, "place": "K", "evidence": [{"source": "S", "value": 1, "w": 2}]})",
       {"evidence[0]", "unknown key 'w'"}},
      {R"({"t": 2, "pose": {"x": 0, "y": 0, "theta": 0, "z": 1}, "fov": {"angle": 1, "range": 1}})",
       {"pose", "unknown key 'z'"}},
      {R"({"t": 2, "pose": {"x": 0, "y": 0, "theta": 0}})", {"'fov'"}},
      {R"({"t": 2, "pose": {"x": 0, "y": 0}, "fov": {"angle": 1, "range": 1}})",
       {"pose", "'theta'"}},
      {R"({"t": 2, "place": "K", "pose": {"x": 0, "y": 0, "theta": 0}, "fov": {"angle": 1, "range": 1}})",
       {"both 'place' and 'pose'"}},
      {R"({"t": 2, "robot": "r1"})", {"exactly one of 'place'"}},
      {R"({"t": 2, "place": "K", "fov": {"angle": 1, "range": 1}})", {"fov", "only allowed"}},
      {R"({"t": 2, "place": "K", "people": []})", {"people", "only allowed"}},
      {R"({"t": 2, "pose": {"x": 0, "y": 0, "theta": 0}, "fov": {"angle": 1, "range": 1}, "evidence": []})",
       {"evidence", "only allowed"}},
      {R"({"t": 2, "pose": {"x": 0, "y": 0, "theta": 0}, "fov": {"angle": 1, "range": 1}, "truth": "a"})",
       {"truth", "only allowed"}},
      {R"({"t": 2, "pose": {"x": 0, "y": 0, "theta": 0}, "fov": {"angle": 0, "range": 1}})",
       {"fov.angle"}},
      {R"({"t": 2, "pose": {"x": 0, "y": 0, "theta": 0}, "fov": {"angle": 6.3, "range": 1}})",
       {"fov.angle"}},
      {R"({"t": 2, "pose": {"x": 0, "y": 0, "theta": 0}, "fov": {"angle": 1, "range": 0}})",
       {"fov.range"}},
      {R"({"t": 2, "pose": {"x": 0, "y": 0, "theta": 0}, "fov": {"angle": 1, "range": 1}, "people": [{"x": 1}]})",
       {"people[0]", "'y'"}},
      {R"({"t": 2, "pose": {"x": 0, "y": 0, "theta": 0}, "fov": {"angle": 1, "range": 1}, "people": [{"x": 1, "y": 1, "truth": "zz"}]})",
       {"people[0].truth", "unknown label 'zz'"}},
      {R"({"t": 2, "place": "K", "truth": "relaxed"})", {"truth", "unknown label 'relaxed'"}},
      {R"({"t": 2, "place": "K", "truth": 1})", {"truth", "string"}},
      {R"({"t": 2, "place": ""})", {"place", "empty"}},
      {R"({"t": 2, "place": 5})", {"place", "string"}},
      {R"({"place": "K"})", {"missing key 't'"}},
      {R"({"t": "2", "place": "K"})", {"t: must be a number"}},
      {R"({"t": 1e999, "place": "K"})", {"overflow"}},
      {R"({"t": 2, "place": "K")", {"not valid JSON"}},
      {R"([1, 2])", {"JSON object"}},
      {R"({"format": "hsm.observations", "version": 1})", {"unknown key 'format'"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.line2);
    const std::string p = dir.Write("bad.jsonl", ok + c.line2 + "\n" + ok);
    std::vector<std::string> parts = c.parts;
    parts.push_back(p + ":2: ");  // every message starts with path:line
    EXPECT_TRUE(ThrowsWith<DataError>([&] { Read(p); }, parts));
  }
}

TEST(ObservationLogReader, MessagesStartWithPathAndLine) {
  TempDir dir;
  const std::string p =
      dir.Write("x.jsonl", "\n\n{\"t\": 2, \"place\": \"K\", \"truth\": \"d\"}\n");
  try {
    Read(p);
    FAIL() << "no exception";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(p + ":3: ", 0), 0u) << e.what();
  }
}

TEST(ObservationLogReader, HeaderErrors) {
  TempDir dir;
  const std::string rec = "{\"t\": 1, \"place\": \"K\"}\n";
  struct Case {
    std::string header;
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases = {
      {R"({"format": "hsm.observations", "version": 1, "labels": ["a", "c", "b"]})",
       {"labels", "differ", "a, c, b", "a, b, c"}},
      {R"({"format": "hsm.observations", "version": 1, "labels": ["a", "b"]})", {"differ"}},
      {R"({"format": "hsm.map", "version": 1})", {"hsm.map"}},
      {R"({"format": "hsm.observations", "version": 2})", {"version 2"}},
      {R"({"format": "hsm.observations", "version": 1, "extra": 0})", {"unknown key 'extra'"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.header);
    const std::string p = dir.Write("h.jsonl", "\n" + c.header + "\n" + rec);
    std::vector<std::string> parts = c.parts;
    parts.push_back(p + ":2");
    EXPECT_TRUE(ThrowsWith<DataError>([&] { Read(p); }, parts));
  }
}

TEST(ObservationLogReader, ToleranceIsAnOption) {
  TempDir dir;
  const std::string p = dir.Write(
      "t.jsonl",
      R"({"t": 0, "place": "K", "evidence": [{"source": "S", "dist": [0.5, 0.25, 0.24]}]})");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { Read(p); }, {"t.jsonl:1:", "sum to 0.99"}));
  const auto obs = Read(p, {.sum_tolerance = 0.02});
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_NEAR(obs[0].evidence[0].dist->at(0), 0.5 / 0.99, 1e-15);
}

TEST(ObservationLogReader, MissingFileIsIoError) {
  TempDir dir;
  EXPECT_TRUE(ThrowsWith<IoError>([&] { Read(dir.File("none.jsonl")); }, {"none.jsonl"}));
}

// ---- Writer -------------------------------------------------------------------------------

std::vector<Observation> SampleObservations() {
  Observation a;
  a.t = 0.1;
  a.robot = "r1";
  a.place = "Kitchen";
  a.evidence = {{"S", Distribution{0.125, 0.375, 0.5}, std::nullopt},
                {"H", std::nullopt, -0.3333333333333333},
                {"L.monitor", Distribution{1, 0, 0}, 2.0}};
  a.truth = "c";
  Observation b;
  b.t = 0.1;  // equal to the previous one
  b.pose = geometry::Pose2{1.0 / 3.0, -2e-7, std::numbers::pi};
  b.fov_rad = 2 * std::numbers::pi;
  b.range_m = 4.5;
  PersonObservation p1;
  p1.id = "p3";
  p1.x = 2.5;
  p1.y = 1e10;
  p1.theta = -1.25;
  p1.evidence = {{"S", Distribution{0.25, 0.25, 0.5}, std::nullopt}};
  p1.truth = "a";
  PersonObservation p2;
  p2.x = -0.0;
  p2.y = 7;
  b.people = {p1, p2};
  Observation c;
  c.t = 1e9 + 0.123456789;
  c.place = "12,-3";
  return {a, b, c};
}

void ExpectSameEvidence(const std::vector<EvidenceTerm>& x, const std::vector<EvidenceTerm>& y) {
  ASSERT_EQ(x.size(), y.size());
  for (size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(x[i].source, y[i].source);
    EXPECT_EQ(x[i].dist, y[i].dist);
    EXPECT_EQ(x[i].value, y[i].value);
  }
}

void ExpectSame(const Observation& x, const Observation& y) {
  EXPECT_EQ(x.t, y.t);
  EXPECT_EQ(x.robot, y.robot);
  EXPECT_EQ(x.place, y.place);
  ASSERT_EQ(x.pose.has_value(), y.pose.has_value());
  if (x.pose) {
    EXPECT_EQ(x.pose->x, y.pose->x);
    EXPECT_EQ(x.pose->y, y.pose->y);
    EXPECT_EQ(x.pose->theta, y.pose->theta);
    EXPECT_EQ(x.fov_rad, y.fov_rad);
    EXPECT_EQ(x.range_m, y.range_m);
  }
  ExpectSameEvidence(x.evidence, y.evidence);
  ASSERT_EQ(x.people.size(), y.people.size());
  for (size_t i = 0; i < x.people.size(); ++i) {
    EXPECT_EQ(x.people[i].id, y.people[i].id);
    EXPECT_EQ(x.people[i].x, y.people[i].x);
    EXPECT_EQ(x.people[i].y, y.people[i].y);
    EXPECT_EQ(x.people[i].theta, y.people[i].theta);
    ExpectSameEvidence(x.people[i].evidence, y.people[i].evidence);
    EXPECT_EQ(x.people[i].truth, y.people[i].truth);
  }
  EXPECT_EQ(x.truth, y.truth);
}

TEST(ObservationLogWriter, RoundTrips) {
  TempDir dir;
  const std::string p = dir.File("out.jsonl");
  const auto written = SampleObservations();
  {
    ObservationLogWriter w(p, kLabels);
    for (const auto& o : written) w.Write(o);
    EXPECT_FALSE(std::filesystem::exists(p));  // nothing at `path` before Close()
    w.Close();
    w.Close();  // a second Close does nothing
  }
  ASSERT_TRUE(std::filesystem::exists(p));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                          std::filesystem::directory_iterator()),
            1);  // no temporary file left
  ObservationLogReader reader(p, kLabels);
  std::vector<Observation> read;
  Observation o;
  while (reader.Next(&o)) read.push_back(o);
  ASSERT_TRUE(reader.header_labels().has_value());
  EXPECT_EQ(*reader.header_labels(), kLabels.names());
  ASSERT_EQ(read.size(), written.size());
  for (size_t i = 0; i < read.size(); ++i) {
    SCOPED_TRACE(i);
    ExpectSame(read[i], written[i]);
    EXPECT_EQ(read[i].line, static_cast<long>(i) + 2);
    EXPECT_EQ(ObservationToJson(read[i]), ObservationToJson(written[i]));
  }
}

TEST(ObservationLogWriter, WritesTheBytesOfTheJsonDocument) {
  // The writer formats records itself; its lines are exactly ObservationToJson(o).dump(), for
  // awkward numbers and strings too.
  TempDir dir;
  std::vector<Observation> written;
  Observation pose;
  pose.robot = "r\"1\\\x01 caf\xc3\xa9";  // quote, backslash, a control byte, UTF-8
  pose.pose = geometry::Pose2{-0.0, 1e-300, 3.0};
  pose.fov_rad = 1.0;
  pose.range_m = 1e21;
  for (double x : {0.1, 1.0, -2.5e-7, 123456789012.0, 1.0 / 3}) {
    PersonObservation p;
    p.id = "p\t" + std::to_string(written.size());
    p.x = x;
    p.y = -x;
    p.theta = x * 7;
    p.evidence = {{"H", std::nullopt, x}, {"S", Distribution{0.5, 0.25, 0.25}, -x}};
    p.truth = "b";
    pose.people.push_back(p);
  }
  for (double t : {0.0, 1.5, 1e9 + 0.125}) {
    pose.t = t;
    written.push_back(pose);
  }
  Observation place;
  place.t = 1e9 + 1;
  place.place = "3,-4";
  place.evidence = {{"S", Distribution{1, 0, 0}, std::nullopt}};
  place.truth = "c";
  written.push_back(place);
  const std::string p = dir.File("o.jsonl");
  {
    ObservationLogWriter w(p, kLabels);
    for (const auto& o : written) w.Write(o);
    w.Close();
  }
  const std::string text = ReadTextFile(p);
  std::vector<std::string> lines;
  for (size_t at = 0, nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1)
    lines.push_back(text.substr(at, nl - at));
  ASSERT_EQ(lines.size(), written.size() + 1);
  for (size_t i = 0; i < written.size(); ++i)
    EXPECT_EQ(lines[i + 1], ObservationToJson(written[i]).dump()) << "record " << i;
  EXPECT_EQ(ReadObservationLog(p, kLabels).size(), written.size());
  // Value rules name the field: a person's theta, an evidence distribution of the wrong size.
  ObservationLogWriter w(dir.File("bad.jsonl"), kLabels);
  Observation bad = written[0];
  bad.people[2].theta = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(ThrowsWith<DataError>([&] { w.Write(bad); }, {"people[2].theta", "finite"}));
  bad = written[0];
  bad.people[1].evidence[1].dist = Distribution{0.5, 0.5};
  EXPECT_TRUE(ThrowsWith<DataError>([&] { w.Write(bad); },
                                    {"people[1].evidence[1].dist", "2 values, expected 3"}));
}

TEST(ObservationLogWriter, RepeatedRecordsAreWrittenAsInFull) {
  TempDir dir;
  const std::string p = dir.File("out.jsonl");
  Observation b = SampleObservations()[1];
  b.people[0].truth.reset();
  std::vector<Observation> written;
  for (double t : {1.0, 2.0, 2.5, 3.0}) {
    b.t = t;
    written.push_back(b);
  }
  written[2].people[1].x = 0.5;  // a change in the middle, then the old people again
  Observation with_truth = SampleObservations()[0];  // a record whose truth follows t
  for (double t : {4.0, 5.0}) {
    with_truth.t = t;
    written.push_back(with_truth);
  }
  {
    ObservationLogWriter w(p, kLabels);
    for (const auto& o : written) w.Write(o);
    w.Close();
  }
  std::vector<std::string> lines;
  const std::string text = ReadTextFile(p);
  for (size_t at = 0, nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1)
    lines.push_back(text.substr(at, nl - at));
  ASSERT_EQ(lines.size(), written.size() + 1);  // the header, then one line per record
  for (size_t i = 0; i < written.size(); ++i)
    EXPECT_EQ(lines[i + 1], ObservationToJson(written[i]).dump()) << "record " << i;
  // A repeat is still checked: time may not go backwards nor be NaN.
  ObservationLogWriter w(dir.File("bad.jsonl"), kLabels);
  b.t = 2;
  w.Write(b);
  b.t = 1;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { w.Write(b); }, {"record 2", "goes backwards"}));
  ObservationLogWriter v(dir.File("nan.jsonl"), kLabels);
  b.t = 2;
  v.Write(b);
  b.t = std::nan("");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { v.Write(b); }, {"record 2", "finite"}));
}

TEST(ObservationLogWriter, ReplacesAnExistingFileOnlyOnClose) {
  TempDir dir;
  const std::string p = dir.Write("out.jsonl", "old\n");
  ObservationLogWriter w(p, kLabels);
  w.Write(SampleObservations()[0]);
  EXPECT_EQ(ReadTextFile(p), "old\n");  // untouched until Close()
  w.Close();
  EXPECT_EQ(Read(p).size(), 1u);
}

TEST(ObservationLogWriter, DestroyedWithoutCloseLeavesNoFile) {
  TempDir dir;
  const std::string p = dir.File("out.jsonl");
  try {
    ObservationLogWriter w(p, kLabels);
    w.Write(SampleObservations()[0]);
    throw std::runtime_error("interrupted");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(std::filesystem::exists(p));
  EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "temporary file left behind";
}

TEST(ObservationLogWriter, RejectsRecordsTheReaderWouldReject) {
  TempDir dir;
  const std::string p = dir.File("out.jsonl");
  ObservationLogWriter w(p, kLabels);
  Observation o = SampleObservations()[0];
  o.truth = "zz";
  EXPECT_TRUE(ThrowsWith<DataError>([&] { w.Write(o); }, {"out.jsonl", "record 1", "zz"}));
  o = SampleObservations()[2];
  w.Write(o);
  o.t -= 1;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { w.Write(o); }, {"out.jsonl", "record 2", "backwards"}));
  Observation both = SampleObservations()[1];
  both.t = 2e9;
  both.place = "K";
  EXPECT_TRUE(ThrowsWith<DataError>([&] { w.Write(both); }, {"record 2", "both"}));
  w.Close();
  EXPECT_EQ(Read(p).size(), 1u);
}

TEST(ObservationLogWriter, UnwritablePathIsIoError) {
  TempDir dir;
  EXPECT_TRUE(ThrowsWith<IoError>(
      [&] { ObservationLogWriter w(dir.File("no/such/dir/out.jsonl"), kLabels); },
      {"no/such/dir/out.jsonl"}));
}

}  // namespace
}  // namespace hsm::io
