#pragma once
// Readers of skeleton data sets (CAD-60, KARD, Florence 3D Actions, UTKinect-Action3D), of
// hsm's own skeleton log and of a ROS 1 bag's skeleton tracker transforms, all onto the one
// skeleton model of hsm/geometry/skeleton.h (15 NITE joints, millimetres, sensor frame,
// anatomical left/right). Layouts: the READMEs of ../shared/data/skeletons/.
//
// File formats (one file = one sequence, except hsm and rosbag):
//   kCad60     one line per frame, comma separated, a comma after the last value allowed:
//              frame number, then joints 1-11 as 9 orientation values, orientation confidence,
//              x, y, z, position confidence (14 values), then joints 12-15 as x, y, z, position
//              confidence: 171 values. Joint order HEAD, NECK, TORSO, LEFT_SHOULDER,
//              LEFT_ELBOW, RIGHT_SHOULDER, RIGHT_ELBOW, LEFT_HIP, LEFT_KNEE, RIGHT_HIP,
//              RIGHT_KNEE, LEFT_HAND, RIGHT_HAND, LEFT_FOOT, RIGHT_FOOT. The position
//              confidence (0 or 1; any value in [0, 1] is accepted) becomes
//              Skeleton::confidence; orientations must be numbers but are not kept. The last
//              line is `END`. A missing END is tolerated (with a warning: the file may be
//              truncated); anything but blank lines after END is a DataError. Frame numbers
//              must be integers >= 0 and strictly increasing; frame_number = the file's number,
//              time_s = (frame - first kept frame) / fps.
//   kKard      15 lines per frame `x y z` (mm, Java float printing, `E` exponents). KARD's
//              left/right names are mirrored (its "right" joints have the smaller x in 98 % of
//              frames, the other sets' "left" joints do): its "right" lines (3-5, 10-12) are
//              read as our LEFT joints and its "left" lines (6-8, 13-15) as our RIGHT joints.
//   kFlorence  15 lines per frame `x y z ` (mm, %.16e or `395.`); spine -> torso,
//              wrist -> hand, ankle -> foot.
//   kUtkinect  20 lines per frame `x y z ` in metres (converted to mm), Kinect SDK order;
//              HipCenter, the wrists and the ankles are not kept.
//   kHsm       hsm skeleton JSON Lines (below); one sequence per track.
//   kRosbag    a ROS 1 bag: a skeleton tracker's joints on its transform topics (/tf), one
//              sequence per tracked user (io/bag_skeletons.h has the rules); times from the
//              header stamps.
// For the line-per-joint formats frame_number is the 0-based frame index in the file and
// time_s = (frame_number - first kept frame_number) / fps; confidences are 1 (the files have
// none).
//
// hsm skeleton log (JSON Lines, written by WriteSkeletonLog):
//   {"format": "hsm.skeletons", "version": 1, "hsm_version": "...", "units": "mm",
//    "joints": ["head", "neck", ..., "right_foot"]}                (required first line;
//        "hsm_version" optional, "units" must be "mm", "joints" the 15 names in enum order)
//   {"t": 12.5, "track": "p1", "frame": 375, "joints": [[x, y, z, conf], ... 15],
//    "person": "s01", "activity": "drink"}                          (one per frame and person)
// "t" (seconds, finite), "track" (non-empty string), "frame" (integer >= 0) and "joints" (15
// arrays [x, y, z, conf]: x, y, z numbers in mm or null for a non-finite value, conf a number in
// [0, 1]) are required; "person" and "activity" (strings) are optional but, within a track,
// must be the same in every record (absent = ""). Unknown keys, and t decreasing within a track,
// are DataErrors; blank lines are skipped. Sequences are the tracks in order of first appearance:
// id = track, t0_s = the first kept t, time_s = t - t0_s, frame_number = "frame". Records of
// different tracks may interleave.
//
// Common rules:
//   * Trailing separators and whitespace, CRLF line ends and trailing blank lines are accepted;
//     counts are strict (values per line, lines per frame, a blank line inside the data). Every
//     error is a DataError "file:line: ..." naming the frame.
//   * A frame with a non-finite coordinate (the text "nan", "inf", "NaN", "Infinity", an
//     overflowing number, or null in hsm logs; for UTKinect also in a joint that is not kept) is
//     DROPPED: a tracker glitch loses one frame, not the recording. Drops are counted in
//     SkeletonReadStats::frames_dropped with one warning per file (first dropped line and frame).
//     A file whose every frame is dropped, or with no frame at all, is a DataError "no frames".
//   * Every sequence gets up_hint = (0, 1, 0): all these sets are y-up in the sensor frame (y is
//     not a height: the sensor is above the floor).
//   * Default frame rates (SkeletonReadOptions::fps = 0): 30 Hz for CAD-60 and KARD (the
//     Kinect's rate) and for Florence and UTKinect too, although for these two the true rate is
//     not recoverable from these files (Florence has no timing at all; the UTKinect files were
//     cut from recordings whose frame numbers were dropped). hsm logs carry their own "t" and
//     ignore fps.
#include <string>
#include <string_view>
#include <vector>

#include "hsm/geometry/skeleton.h"

namespace hsm::io {

enum class SkeletonFormat { kCad60, kKard, kFlorence, kUtkinect, kHsm, kRosbag };

// "cad60", "kard", "florence", "utkinect", "hsm", "rosbag"; UsageError listing the choices
// otherwise.
SkeletonFormat ParseSkeletonFormat(std::string_view name);
std::string_view FormatName(SkeletonFormat f);

struct SkeletonReadOptions {
  // Frames per second (> 0), or 0 = the format's default: 30 Hz for CAD-60, KARD, Florence and
  // UTKinect (for Florence and UTKinect the true rate is not recoverable from these files).
  // Ignored for hsm logs and bags (they carry their times). Negative or non-finite: ConfigError.
  double fps = 0;
};

struct SkeletonReadStats {
  long frames_read = 0;     // frames kept (returned in sequences)
  long frames_dropped = 0;  // frames dropped for a non-finite coordinate
  std::vector<std::string> warnings;
};

// Reads one file. For the line-per-joint formats and CAD-60 one file = one sequence (id = file
// stem, source = path, person and activity empty); an hsm log may hold several tracks -> one
// sequence per track id, a bag one per tracked user. Adds to *stats (frames, warnings); with stats
// == nullptr, warnings go to LogWarning. Throws IoError (unreadable file), DataError (malformed
// content), ConfigError (bad options).
std::vector<geometry::SkeletonSequence> ReadSkeletonFile(const std::string& path,
                                                         SkeletonFormat format,
                                                         const SkeletonReadOptions& opt = {},
                                                         SkeletonReadStats* stats = nullptr);

struct SkeletonDataset {
  std::vector<geometry::SkeletonSequence> sequences;
  SkeletonReadStats stats;
};

// Loads a data set. `path` is a folder (every regular file in it and in its sub-folders whose
// name fits the format's pattern, in order of their path below the folder; README.md and other
// files are ignored) or a single file. Patterns and labels from the file name:
//   KARD      aAA_sSS_eEE_realworld.txt   activity AA (01-18), person sSS
//   Florence  aAA_sS_idN.txt              activity AA (01-09), person S (1-10)
//   UTKinect  aAA_sSS_eEE.txt             activity AA (01-10), person sSS
//   CAD-60    *.txt                       none: from CAD-60's activityLabel.txt files or a
//                                         labels CSV (below)
//   hsm       *.jsonl                     the records' "person" / "activity"
//   rosbag    *.bag                       none (a labels CSV gives them per bag)
// Persons are normalised to two digits ("s01" .. "s10"); activities are the data set's action
// names in snake_case (KARD 14 "walk", 15 "phone_call", 16 "drink", 17 "sit_down"; Florence 02
// "drink_from_bottle", 03 "answer_phone", 05 "tight_lace", 08 "read_watch"; UTKinect 05
// "carry", 09 "wave_hands"; see the .cc for the full tables). An activity number outside the
// table is a DataError unless the labels CSV names the file. A single file whose name does not
// fit the pattern is read with unknown person and activity (and a warning).
//
// CAD-60 as distributed (datasets/cad60/README.md): folders data1 ... data4, one person each,
// with the recordings <10-digit id>.txt and activityLabel.txt, one line `id,activity,...` per
// recording. Every activityLabel.txt below `path` (or beside a single file) labels the
// recordings of its folder: person "person<N>" for data<N> (any other folder: its name),
// activity the name in snake_case ("talking on the phone" -> "talking_on_the_phone", "cooking
// (chopping)" -> "cooking_chopping"). DataError naming the file and line for an empty id or
// activity, a recording listed twice or one that does not exist; naming the folder for a
// data<N> folder of recordings without activityLabel.txt. Recordings no activityLabel.txt lists
// are skipped with a warning. Without a labels CSV and without any activityLabel.txt, CAD-60 is
// a ConfigError.
//
// `labels_csv` (when non-empty): a CSV file, no quoting, header `file,person,activity`, then one
// row per data file; fields are trimmed, blank lines skipped. `file` is relative to the folder
// (a file name or a path into a sub-folder, e.g. person1/a01_still_1.txt; for a single-file
// `path`, relative to its folder), or an absolute path into it. A row gives (overrides) the
// file's person and activity, for every track of an hsm log; CAD-60's activityLabel.txt files
// are then not read. DataError naming the CSV path and line for: a wrong header, a wrong column
// count, an empty field, a file that does not exist in the folder or does not fit the format's
// pattern, a file named twice. A data file with no row is SKIPPED, with a warning in
// stats.warnings.
//
// Sequence ids must be unique (DataError; e.g. two sub-folders holding a file of the same
// name). No data file at all (empty folder, or every file skipped): DataError. A path that does
// not exist: IoError.
SkeletonDataset LoadSkeletonDataset(const std::string& path, SkeletonFormat format,
                                    const std::string& labels_csv = "",
                                    const SkeletonReadOptions& opt = {});

// Writes `sequences` as an hsm skeleton log (format above), atomically (temporary file, then
// rename). Sequences are written one after another, frame by frame, with t = t0_s + time_s[i],
// frame = frame_number[i] (or i when frame_number is empty), and "person" / "activity" on every
// record when non-empty. Numbers are printed in shortest round-trip form, so reading the log
// back gives the same ids, persons, activities, positions, confidences and frame numbers. Times
// read back as t0_s' = t0_s + time_s[0] and time_s' = (t0_s + time_s) - t0_s': bit-identical
// when time_s[0] == 0 (as every reader returns) and t0_s == 0 (the data sets' case), otherwise
// within one rounding of t (t0_s + time_s is not exact in floating point). DataError for an empty
// or duplicate id, a sequence without frames, time_s / frame_number sizes that do not match the
// frames, a decreasing time_s, a negative frame number, a non-finite position or time, or a
// confidence outside [0, 1].
void WriteSkeletonLog(const std::string& path,
                      const std::vector<geometry::SkeletonSequence>& sequences);

}  // namespace hsm::io
