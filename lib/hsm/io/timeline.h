#pragma once
// Activity timelines of the ECAI-2016 temporal-context benchmark (Coppola et al.), e.g.
// ../shared/data/timelines/aruba: activity.min and location.min hold one integer per line, one
// line per minute (1440 a day, line 0 = midnight of day 1); activity ids are 0-based indices into
// activity.names, location values are 1-based indices into location.names. The activity "None"
// means "no ground truth".
#include <optional>
#include <string>
#include <vector>

#include "hsm/core/labels.h"

namespace hsm::io {

struct Timeline {
  std::string dir;
  std::vector<std::string> activity_names;  // trimmed
  std::vector<std::string> location_names;  // trimmed
  std::vector<int> activity;                // per minute, 0-based id
  std::vector<int> location;                // per minute, 0-based (file value - 1)
  std::optional<int> none_activity;         // id of "None" when present
  static constexpr int kMinutesPerDay = 1440;
  long long minutes() const { return static_cast<long long>(activity.size()); }
  int days() const {
    return static_cast<int>((activity.size() + kMinutesPerDay - 1) / kMinutesPerDay);
  }
};

// Loads and checks a timeline folder (activity.names, location.names, activity.min,
// location.min). Names are trimmed. Throws DataError naming file and line for: non-integer or
// empty lines, ids outside the names files, location value 0, files of different lengths, empty
// files, duplicate names; IoError for a missing or unreadable file.
Timeline LoadTimeline(const std::string& dir);

// A K x K row-stochastic matrix from a whitespace-separated text file (e.g. confusion.matrix),
// one row per line (blank lines ignored). Rows are renormalised when they sum to 1 within
// `tolerance`; a wrong count, a negative or non-finite value or a bad row sum is a DataError
// naming file and line.
std::vector<std::vector<double>> LoadMatrix(const std::string& path, int k,
                                            double tolerance = 0.02);

// A mapping of one label set onto another, from a strict YAML file
//   format: hsm.label-mapping
//   version: 1
//   labels: [target names...]
//   map: {source_name: target_name | null}
// Every source label in `from` must appear in `map` (null = excluded, index -1), so a label
// forgotten in the file is an error rather than a silent exclusion. A target name not in
// `labels`, a source name not in `from`, a missing source label or an unknown top-level key is
// a ConfigError naming the file and the key.
struct LabelMapping {
  LabelSet to;
  std::vector<int> index;  // per source label (order of `from`): target index or -1 (excluded)
};
// With `allow_absent_sources`, the mapping may also name source labels that `from` lacks (a
// data set's mapping used on a subset of its files); their targets are still checked.
LabelMapping LoadLabelMapping(const std::string& path, const std::vector<std::string>& from,
                              bool allow_absent_sources = false);

}  // namespace hsm::io

namespace hsm::io {
// Writes a timeline folder in the same format (activity.min, location.min with 1-based values,
// activity.names, location.names), each file atomically.
void WriteTimeline(const Timeline& timeline, const std::string& dir);
}  // namespace hsm::io
