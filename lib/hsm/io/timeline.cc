#include "hsm/io/timeline.h"

#include <charconv>
#include <cmath>
#include <set>
#include <string_view>

#include "hsm/core/config.h"
#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/json.h"
#include "hsm/io/text_lines.h"

namespace hsm::io {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  return s;
}

// One name per line, trimmed; trailing blank lines are ignored, other blank lines and
// duplicates are errors.
std::vector<std::string> ReadNames(const std::string& path) {
  const std::string text = ReadTextFile(path);
  std::vector<std::string> names;
  long blank_line = 0;  // first blank line not yet followed by a name
  std::set<std::string_view> seen;
  ForEachLine(text, [&](long line, std::string_view raw) {
    const std::string_view name = Trim(raw);
    if (name.empty()) {
      if (!blank_line) blank_line = line;
      return;
    }
    HSM_CHECK(!blank_line, DataError, Where(path, blank_line),
              "empty line (expected one name per line)");
    HSM_CHECK(IsValidUtf8(name), DataError, Where(path, line), "not valid UTF-8 text");
    HSM_CHECK(seen.insert(name).second, DataError, Where(path, line), "name '", name,
              "' appears twice");
    names.emplace_back(name);
  });
  HSM_CHECK(!names.empty(), DataError, Where(path), "empty file (expected one name per line)");
  return names;
}

// One non-negative decimal integer per line (surrounding spaces and '\r' allowed), parsed
// from a single read of the whole file.
std::vector<int> ReadIntegers(const std::string& path) {
  const std::string text = ReadTextFile(path);
  HSM_CHECK(!text.empty(), DataError, Where(path), "empty file (expected one integer per line)");
  std::vector<int> values;
  values.reserve(text.size() / 2 + 1);
  const char* p = text.data();
  const char* const end = p + text.size();
  long line = 0;
  while (p < end) {
    ++line;
    while (p < end && *p != '\n' && IsSpace(*p)) ++p;
    const char* digits = p;
    long long v = 0;
    while (p < end && *p >= '0' && *p <= '9' && p - digits < 10) v = v * 10 + (*p++ - '0');
    const bool have_digits = p > digits;
    while (p < end && *p != '\n' && IsSpace(*p)) ++p;
    if (!have_digits || (p < end && *p != '\n') || v > 1000000000) {
      const char* line_end = p;
      while (line_end < end && *line_end != '\n') ++line_end;
      const char* line_start = digits;
      while (line_start > text.data() && line_start[-1] != '\n') --line_start;
      std::string_view raw(line_start, static_cast<size_t>(line_end - line_start));
      if (Trim(raw).empty())
        throw DataError(Where(path, line) + "empty line (expected one integer per line)");
      if (raw.size() > 40) raw = raw.substr(0, 40);
      throw DataError(Where(path, line) + "expected one non-negative integer, found '" +
                      std::string(raw) + "'");
    }
    values.push_back(static_cast<int>(v));
    if (p < end) ++p;  // the '\n'
  }
  return values;
}

}  // namespace

Timeline LoadTimeline(const std::string& dir) {
  Timeline t;
  t.dir = dir;
  const std::string activity_names = JoinPath(dir, "activity.names");
  const std::string location_names = JoinPath(dir, "location.names");
  const std::string activity_min = JoinPath(dir, "activity.min");
  const std::string location_min = JoinPath(dir, "location.min");
  t.activity_names = ReadNames(activity_names);
  t.location_names = ReadNames(location_names);
  t.activity = ReadIntegers(activity_min);
  t.location = ReadIntegers(location_min);

  HSM_CHECK(t.activity.size() == t.location.size(), DataError, activity_min, " has ",
            t.activity.size(), " lines but ", location_min, " has ", t.location.size(),
            " (expected one line per minute in both)");

  const int num_activities = static_cast<int>(t.activity_names.size());
  for (size_t i = 0; i < t.activity.size(); ++i) {
    HSM_CHECK(t.activity[i] < num_activities, DataError,
              Where(activity_min, static_cast<long>(i) + 1), "activity id ", t.activity[i], " but ",
              activity_names, " has only ", num_activities, " names (ids 0..", num_activities - 1,
              "): names file has fewer names than ids");
  }
  const int num_locations = static_cast<int>(t.location_names.size());
  for (size_t i = 0; i < t.location.size(); ++i) {
    const int v = t.location[i];
    HSM_CHECK(v != 0, DataError, Where(location_min, static_cast<long>(i) + 1),
              "location value 0 (values are 1-based indices into ", location_names, ")");
    HSM_CHECK(v <= num_locations, DataError, Where(location_min, static_cast<long>(i) + 1),
              "location value ", v, " but ", location_names, " has only ", num_locations,
              " names (values 1..", num_locations, "): names file has fewer names than ids");
    t.location[i] = v - 1;
  }

  for (int i = 0; i < num_activities; ++i)
    if (t.activity_names[i] == "None") t.none_activity = i;
  return t;
}

std::vector<std::vector<double>> LoadMatrix(const std::string& path, int k, double tolerance) {
  HSM_CHECK(k > 0, ConfigError, Where(path), "matrix size must be positive, not ", k);
  HSM_CHECK(tolerance >= 0, ConfigError, Where(path), "row-sum tolerance must be >= 0, not ",
            tolerance);
  const std::string text = ReadTextFile(path);
  std::vector<std::vector<double>> m;
  m.reserve(k);
  long last_line = 0;
  ForEachLine(text, [&](long line, std::string_view raw) {
    last_line = line;
    std::string_view rest = Trim(raw);
    if (rest.empty()) return;  // blank lines are not rows
    HSM_CHECK(static_cast<int>(m.size()) < k, DataError, Where(path, line), "more than ", k,
              " rows (expected a ", k, " x ", k, " matrix)");
    std::vector<double> row;
    row.reserve(k);
    while (!rest.empty()) {
      size_t n = 0;
      while (n < rest.size() && !IsSpace(rest[n])) ++n;
      const std::string_view tok = rest.substr(0, n);
      double v = 0;
      const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
      HSM_CHECK(ec == std::errc() && ptr == tok.data() + tok.size(), DataError, Where(path, line),
                "column ", row.size() + 1, ": '", tok, "' is not a number");
      HSM_CHECK(std::isfinite(v) && v >= 0, DataError, Where(path, line), "column ", row.size() + 1,
                ": ", tok, " is not a finite value >= 0");
      row.push_back(v);
      rest = Trim(rest.substr(n));
    }
    HSM_CHECK(static_cast<int>(row.size()) == k, DataError, Where(path, line), "row has ",
              row.size(), " values, expected ", k);
    CheckDistribution(row, tolerance, Where(path, line) + "row " + std::to_string(m.size()) + ": ");
    Normalize(row);
    m.push_back(std::move(row));
  });
  HSM_CHECK(static_cast<int>(m.size()) == k, DataError, Where(path, last_line),
            "end of file after ", m.size(), " rows (expected a ", k, " x ", k, " matrix)");
  return m;
}

LabelMapping LoadLabelMapping(const std::string& path, const std::vector<std::string>& from,
                              bool allow_absent_sources) {
  const Config c = Config::LoadFile(path);
  std::string format;
  HSM_CHECK(c.Get("format", &format), ConfigError, c.Where("format"),
            "missing (expected hsm.label-mapping)");
  HSM_CHECK(format == "hsm.label-mapping", ConfigError, c.Where("format"), "is '", format,
            "', expected hsm.label-mapping");
  int version = 0;
  HSM_CHECK(c.Get("version", &version), ConfigError, c.Where("version"), "missing (expected 1)");
  HSM_CHECK(version == 1, ConfigError, c.Where("version"), version,
            " is not supported (this hsm reads version 1)");
  std::vector<std::string> labels;
  HSM_CHECK(c.Get("labels", &labels), ConfigError, c.Where("labels"),
            "missing (expected the list of target label names)");
  LabelMapping m;
  try {
    m.to = LabelSet(labels);
  } catch (const ConfigError& e) {
    throw ConfigError(c.Where("labels") + e.what());
  }
  YAML::Node map;
  HSM_CHECK(c.Get("map", &map), ConfigError, c.Where("map"),
            "missing (expected a map of source label: target label or null)");
  HSM_CHECK(map.IsMap(), ConfigError, c.Where("map"),
            "must be a map of source label: target label or null");
  c.Finish();

  m.index.assign(from.size(), -1);
  std::vector<bool> mapped(from.size(), false);
  for (const auto& kv : map) {
    HSM_CHECK(kv.first.IsScalar(), ConfigError, c.Where("map"), "keys must be label names");
    const std::string src = kv.first.as<std::string>();
    const std::string where = c.Where("map." + src);
    // The target: -1 for null (excluded), else its index in `labels`.
    int target = -1;
    if (!kv.second.IsNull()) {
      HSM_CHECK(kv.second.IsScalar(), ConfigError, where, "must be a target label name or null");
      const std::string dst = kv.second.as<std::string>();
      const auto j = m.to.Find(dst);
      if (!j) {
        std::string all;
        for (const auto& n : m.to.names()) all += (all.empty() ? "" : ", ") + n;
        throw ConfigError(where + "target '" + dst + "' is not in labels (" + all + ")");
      }
      target = *j;
    }
    size_t i = 0;
    while (i < from.size() && from[i] != src) ++i;
    if (i == from.size()) {
      if (allow_absent_sources) continue;  // a label of the data set absent from this subset
      std::string all;
      for (const auto& n : from) all += (all.empty() ? "" : ", ") + n;
      throw ConfigError(where + "unknown source label (source labels: " + all + ")");
    }
    HSM_CHECK(!mapped[i], ConfigError, where, "mapped twice");
    mapped[i] = true;
    m.index[i] = target;
  }
  for (size_t i = 0; i < from.size(); ++i)
    HSM_CHECK(mapped[i], ConfigError, c.Where("map"), "source label '", from[i],
              "' is not mapped (write '", from[i], ": null' to exclude it)");
  return m;
}

}  // namespace hsm::io

namespace hsm::io {

void WriteTimeline(const Timeline& tl, const std::string& dir) {
  HSM_CHECK(tl.activity.size() == tl.location.size(), DataError,
            "WriteTimeline: activity and location timelines differ in length");
  MakeDirs(dir);
  std::string act, loc, an, ln;
  act.reserve(tl.activity.size() * 3);
  loc.reserve(tl.location.size() * 3);
  for (size_t i = 0; i < tl.activity.size(); ++i) {
    act += std::to_string(tl.activity[i]) + "\n";
    loc += std::to_string(tl.location[i] + 1) + "\n";  // the format's locations are 1-based
  }
  for (const auto& n : tl.activity_names) an += n + "\n";
  for (const auto& n : tl.location_names) ln += n + "\n";
  AtomicWriteFile(JoinPath(dir, "activity.min"), act);
  AtomicWriteFile(JoinPath(dir, "location.min"), loc);
  AtomicWriteFile(JoinPath(dir, "activity.names"), an);
  AtomicWriteFile(JoinPath(dir, "location.names"), ln);
}

}  // namespace hsm::io
