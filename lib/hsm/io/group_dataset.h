#pragma once
// Reader of the conversational-group (F-formation) data sets of ../shared/data/groups/
// (Coffee Break, GDet, Synthetic; layout and traps in that folder's README.md).
//
// One sequence = one folder holding
//   features.txt     `frame <t>` lines, each followed by zero or more person lines
//                    `<id> <x> <y> <theta>`: integer id, position in the file's unit (the sets
//                    are in centimetres: GroupReadOptions::unit_m = 0.01), orientation in
//                    radians (the sets use [0, 2 pi)).
//   groundtruth.txt  optional: `frame <t>` lines, each followed by one line per annotated
//                    conversational group, its member ids separated by spaces (>= 2 members;
//                    singletons are never listed). Frames without a block are unannotated.
//   settings.json    optional: the source's parameters (kept as Json, not interpreted).
//
// Rules (every violation is a DataError "file:line: ..." saying what was expected):
//   * Blank lines, surrounding whitespace and CRLF line ends are accepted; tokens are separated
//     by spaces or tabs. Anything else that does not parse is an error: a line that is neither
//     `frame <t>` nor a record of the right shape, a non-integer t or id, extra tokens.
//   * t is an integer; frames must be strictly increasing in t (a repeated or decreasing t is
//     an error), in both files. A person or group line before the first `frame` line is an
//     error.
//   * Person values must be finite (nan / inf / an overflowing number is an error: these data
//     sets have no tracker glitches to drop, so a non-finite value means a broken file), |x|
//     and |y| at most GroupReadOptions::max_abs_position_m after conversion, and theta within
//     [-2 pi, 2 pi] (with a 1e-6 rad tolerance for 12-digit printing); theta is kept as read.
//   * An id listed twice in one features frame, or twice in one ground-truth frame (in one
//     group or in two), is an error; so is a ground-truth group with fewer than 2 members and
//     a ground-truth `t` that has no features frame.
//   * Ground-truth members absent from the features frame of the same t are KEPT in the group
//     (a detector missed them: the evaluation counts such groups as harder to match) and
//     counted in GroupFrame::missing_members.
//   * Empty frames (no person, no group) are fine.
#include <string>
#include <vector>

#include "hsm/core/json.h"

namespace hsm::io {

struct GroupReadOptions {
  double unit_m = 0.01;               // metres per file unit of x and y (> 0): centimetres
  double max_abs_position_m = 1.0e4;  // larger |x| or |y|, metres, is a DataError (> 0)
  void Check() const;                 // ConfigError naming the bad field
};

struct GroupPerson {
  int id = 0;
  double x_m = 0, y_m = 0;  // metres (file units times unit_m)
  double theta_rad = 0;     // orientation in the x-y plane, radians, as read
};

struct GroupFrame {
  long t = 0;                            // the file's frame index or video frame number
  std::vector<GroupPerson> people;       // in file order
  bool annotated = false;                // has a ground-truth block
  std::vector<std::vector<int>> groups;  // ground truth: member ids, each group sorted; groups
                                         // in file order
  int missing_members = 0;               // ground-truth ids absent from `people`
};

struct GroupSequence {
  std::string name;  // path relative to the root given to LoadGroupSequences ("coffeebreak/seq1"),
                     // or the folder's base name
  std::string dir;   // the folder
  std::vector<GroupFrame> frames;  // increasing t
  Json settings;                   // settings.json, or null when absent

  long Detections() const;         // person lines over all frames
  long AnnotatedFrames() const;    // frames with a ground-truth block
  long GroundTruthGroups() const;  // groups over all annotated frames
  long MissingMembers() const;     // sum of missing_members
};

// Reads the sequence in `dir` (features.txt required: IoError when absent or unreadable).
// name = the folder's base name.
GroupSequence ReadGroupSequence(const std::string& dir, const GroupReadOptions& options = {});

// `root_or_dir` holding features.txt is one sequence (named by its base name). Otherwise every
// folder below it (recursively; symlinks followed) holding features.txt is a sequence, named by
// its path relative to root_or_dir with '/' separators, sorted by name; folders below a sequence
// folder are not searched. No sequence found: DataError; a path that is not a folder: IoError.
std::vector<GroupSequence> LoadGroupSequences(const std::string& root_or_dir,
                                              const GroupReadOptions& options = {});

}  // namespace hsm::io
