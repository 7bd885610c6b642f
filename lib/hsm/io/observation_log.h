#pragma once
// hsm's observation log: JSON Lines, one record per observation (docs/formats.md, "Observation
// log").
//
//   {"format": "hsm.observations", "version": 1, "labels": ["concentrating", ...]}   (optional
//       first line; when present its labels must equal the replay's label set)
//   {"t": 60.0, "robot": "r1", "place": "Kitchen",
//    "evidence": [{"source": "S", "dist": [0.1, ...]}, {"source": "H", "value": 0.42}],
//    "truth": "relaxed"}
//   {"t": 61.0, "robot": "r1", "pose": {"x": 1.0, "y": 2.0, "theta": 0.5},
//    "fov": {"angle": 1.2, "range": 4.0},
//    "people": [{"id": "p3", "x": 2.5, "y": 2.2, "theta": 3.1,
//                "evidence": [{"source": "S", "dist": [...]}], "truth": "social"}]}
//
// The header may also carry "hsm_version" (a string, written by ObservationLogWriter); the
// reader ignores it. Blank lines are skipped. Record keys:
//   "t"         required, finite number (seconds); never smaller than the previous record's t
//   "robot"     optional string
//   exactly one of
//     "place"   non-empty string; may carry "evidence" and "truth"
//     "pose"    {"x", "y", "theta"} numbers; requires "fov" {"angle" in (0, 2 pi], "range" > 0};
//               may carry "people"
//   "evidence"  array of {"source": non-empty string, "dist": K numbers, "value": number}, with
//               at least one of "dist" / "value"; "dist" must be a distribution within
//               ObservationLogOptions::sum_tolerance and is renormalised
//   "people"    array of {"id"?: string, "x", "y": numbers, "theta"?: number, "evidence"?,
//               "truth"?}
//   "truth"     a label name of the replay's label set
// Every error message starts with "path:line: ".
//
// A record observes either one cell ("place": a named place or "ix,iy" grid cell, with per-cell
// evidence) or, with a robot "pose" and "fov", every cell in the camera's field of view and line
// of sight, with per-person evidence applied to the cells in each person's nearby region.
// Timestamps are seconds and must not go backwards. Unknown keys are errors.
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/core/file.h"
#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/geometry/pose.h"

namespace hsm::io {

struct EvidenceTerm {
  std::string source;                // evidence source name, e.g. "S", "H", "L.monitor"
  std::optional<Distribution> dist;  // P(E | source), K values summing to 1
  std::optional<double> value;       // scalar evidence C (turned into P(E|C) by eq. 2.5)
  bool operator==(const EvidenceTerm&) const = default;
};

struct PersonObservation {
  std::string id;               // optional track id ("" when absent)
  double x = 0, y = 0;          // metres, map frame
  std::optional<double> theta;  // radians
  std::vector<EvidenceTerm> evidence;
  std::optional<std::string> truth;  // ground-truth context label
  bool operator==(const PersonObservation&) const = default;
};

struct Observation {
  double t = 0;                           // seconds
  std::string robot;                      // "" when absent
  std::optional<std::string> place;       // observed cell (named place or "ix,iy")
  std::optional<geometry::Pose2> pose;    // robot/camera pose (map frame)
  double fov_rad = 0;                     // horizontal field of view, radians (with pose)
  double range_m = 0;                     // sensing range, metres (with pose)
  std::vector<EvidenceTerm> evidence;     // per-cell evidence (with place)
  std::vector<PersonObservation> people;  // per-person evidence (with pose)
  std::optional<std::string> truth;       // ground truth of `place`
  long line = 0;                          // 1-based line in the source file
};

struct ObservationLogOptions {
  double sum_tolerance = 1e-3;  // |sum(dist) - 1| allowed for evidence distributions
};

// Streams records from a log; every error names the file and line. `labels` gives K and the
// names that "truth" may take.
class ObservationLogReader {
 public:
  ObservationLogReader(const std::string& path, const LabelSet& labels,
                       ObservationLogOptions options = {});
  // Reads the next record; false at the end of the file.
  bool Next(Observation* out);
  const std::string& path() const { return path_; }
  // Labels named by the header line, if there was one.
  const std::optional<std::vector<std::string>>& header_labels() const { return header_labels_; }

 private:
  Observation Parse(const Json& j, long line) const;
  void ParseHeader(const Json& j, long line);
  std::string path_;
  LabelSet labels_;
  ObservationLogOptions options_;
  std::ifstream in_;
  long line_ = 0;
  bool seen_first_ = false;  // a non-blank line was read (the header can only be the first)
  double last_t_ = -1e300;
  long last_t_line_ = 0;
  std::optional<std::vector<std::string>> header_labels_;
};

// Reads a whole log into memory.
std::vector<Observation> ReadObservationLog(const std::string& path, const LabelSet& labels,
                                            ObservationLogOptions options = {});

// Record -> JSON in the schema the reader checks (empty robot / evidence / people and absent
// truth are omitted; `line` is not written).
Json ObservationToJson(const Observation& o);

// Writes a log atomically: a header line with the labels, then one compact JSON object per
// record, to `path.tmp.<pid>`; Close() flushes it and renames it over `path`. Destroyed without
// Close() (an exception), the temporary file is removed and `path` untouched. Write() checks each
// record as the reader would (DataError "path: record N: ..."), so a written log always reads
// back with the default options.
class ObservationLogWriter {
 public:
  ObservationLogWriter(const std::string& path, const LabelSet& labels);
  ~ObservationLogWriter();
  ObservationLogWriter(const ObservationLogWriter&) = delete;
  ObservationLogWriter& operator=(const ObservationLogWriter&) = delete;
  void Write(const Observation& o);
  void Close();

 private:
  LabelSet labels_;
  AtomicFileWriter out_;
  long records_ = 0;
  // The last record written (its t is the time the next may not go below) and its line: a
  // record that repeats it but for t (a tracker that updates slower than the camera) is checked
  // and written by changing t alone.
  Observation last_;
  std::string last_line_, last_t_text_;  // ... and its t as the line has it
};

}  // namespace hsm::io
