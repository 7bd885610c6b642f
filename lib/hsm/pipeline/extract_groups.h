#pragma once
// hsm extract groups: human-human / human-object evidence (thesis eq. 2.12, 2.14, 2.15) and
// conversational groups from F-formation data sets or hsm observation logs.
//
// `hsm extract groups`: human-human (and human-object) evidence of every person of every frame
// (perception/human_evidence.h), written as observation logs for `hsm map-replay`, a per-person
// sample table for `hsm fit-logistic`, and, on the F-formation data sets, detected groups
// scored against the ground truth.
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/eval/group_eval.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/io/csv.h"
#include "hsm/io/group_dataset.h"
#include "hsm/perception/group_detection.h"
#include "hsm/perception/human_evidence.h"
#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct GroupExtractOptions {
  perception::HumanEvidenceOptions evidence;
  perception::GroupDetectionOptions detection;
  double fps = 1.0;  // frame numbers per second: a record's t = frame t / fps (> 0)
  // Ground truth written to the log: people in an annotated group get group_label; people of an
  // annotated frame in no group get alone_label ("" = no truth). Labels must be in the set.
  std::string group_label = "social";
  std::string alone_label;
  double map_resolution_m = 0.1;             // the free scene map written beside each log (> 0)
  double map_margin_m = 2.0;                 // around the people's extent (>= 0)
  void Check(const LabelSet& labels) const;  // ConfigError naming the bad field
  Json ToJson() const;
};

struct GroupExtractSummary {
  std::string sequence;
  long frames = 0, people = 0, annotated_frames = 0;
  long inexact_covers = 0;     // people whose line cover fell back (not the proven minimum)
  eval::GroupScore detection;  // on the annotated frames
};

// For one sequence, writes into `dir` (created): evidence.jsonl (hsm.observations: one pose
// record per frame, an overhead camera at the scene's centre seeing everything, each person with
// the H evidence values and their truth), scene.yaml + scene.pgm (free space around the people,
// for map-replay's --map), groups.jsonl (per frame: t, detected groups, ground truth), and
// writes one row per person and frame to `people` (columns of PeopleCsvHeader(); may be null).
// Every file is streamed: memory does not grow with the sequence's length.
GroupExtractSummary ExtractGroupSequence(const io::GroupSequence& seq, const LabelSet& labels,
                                         const GroupExtractOptions& o, const std::string& dir,
                                         io::CsvWriter* people);

// sequence, set, t, id, x_m, y_m, theta_rad, nearby, lines, exact, <mprox source>,
// <ord source>, <maxprox source>, detected_size (members of the person's detected group, 1
// alone), detected_group (index within the frame, -1 alone), truth ("social" / "alone" in
// annotated frames: in a ground-truth group or not; "" otherwise).
std::vector<std::string> PeopleCsvHeader(const perception::HumanEvidenceOptions& o);

// Adds the H (and L, for `objects`) evidence values to every person of every pose record of an
// observation log, writing a new log; other records and terms are kept. Terms of the same
// sources already present are replaced. Returns the number of people given evidence.
long AddEvidenceToLog(const std::string& in_path, const std::string& out_path,
                      const LabelSet& labels, const grid::OccupancyGrid* occupancy,
                      const std::vector<perception::SceneObject>& objects,
                      const perception::HumanEvidenceOptions& o);

// Static objects of a scene: YAML `objects: [{class: monitor, x: 1.0, y: 2.0, theta: 0.5}]`
// (theta optional), ConfigError on a class missing from `table` (when it has classes); or the
// objects.jsonl of hsm extract objects (a path ending in .jsonl): every classified object with
// a map frame (--camera-pose), its class read through the table's detected_as (objects of
// classes the table does not know are left out with a warning), its position the map-frame
// centroid, an oriented class facing the camera that saw it (map.theta); records of one class
// within 0.25 m of each other (one object in several frames) are one object at their mean
// position. DataError naming the line on a record without a map frame.
std::vector<perception::SceneObject> LoadSceneObjects(const std::string& path,
                                                      const perception::ObjectContextTable& table);

struct ExtractGroupsOptions {
  RunOptions run;  // the common flags the command takes
  // <inputs>: group data set folder(s) and/or observation logs (.jsonl)
  std::vector<std::string> inputs;
  std::string map_yaml;  // --map: occupancy map for line of sight (logs)
  // --objects: YAML objects: [{class, x, y, theta?}] of the scene, or objects.jsonl of hsm
  // extract objects (logs): adds L.<class>
  std::string objects;
  // --alone-label: truth of people of an annotated frame in no group (default: none)
  std::string alone_label;
  std::string group_label;  // --group-label: truth of people in an annotated group (default social)
  std::string method;       // --method: group detector: ospace (default) or proximity
  double unit_m = 0.01;     // --unit-m: metres per position unit of the data sets
  double fps = 1.0;         // --fps: frame numbers per second (record t = frame / fps)
};

// Runs `hsm extract groups` (docs/commands/groups.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunExtractGroups(const ExtractGroupsOptions& o);

}  // namespace hsm::pipeline
