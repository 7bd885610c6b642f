#pragma once
// Skeleton tracks from a ROS 1 bag's transform topics (skeleton format `rosbag`), onto hsm's
// skeleton model (hsm/geometry/skeleton.h: 15 NITE joints, millimetres, sensor frame).
//
// A skeleton tracker on ROS 1 publishes its joints as transforms: openni_tracker (OpenNI / NITE,
// the tracker of CAD-60's recordings) sends one transform per joint per frame on /tf, parent the
// camera's frame (`openni_depth_frame` by default), child `<joint>_<user>` (head_1, neck_1,
// torso_1, left_shoulder_1, ..., right_foot_1: the 15 joints of the model, by their names in it).
// Read from every topic of type tf2_msgs/TFMessage or tf/tfMessage (one topic after the other,
// each in the bag's order; their messages are read once in a watched child first, as rosbag.h
// says):
//   * joints: transforms whose child frame's last path component is `<joint>_<N>`; what comes
//     before it is a tf_prefix (`cam1/head_1`), one tracker of several; every other transform
//     (the robot's own frames, the camera's) is ignored;
//   * tracks: one per tracker and user number, in order of first appearance; id
//     `<bag stem>_user<N>` (with a prefix `<bag stem>_<prefix>_user<N>`, slashes as `_`);
//     person and activity unknown (a labels CSV gives them per bag);
//   * frames: a user's joints in message order, a frame ending when a joint comes again or its
//     stamp is more than half the tracker's frame period from the frame's first (the period: the
//     median interval between a joint's successive stamps, per user; a tracker stamps the joints
//     of one frame together, or within a fraction of it, as openni_tracker's ros::Time::now()
//     per joint does). A frame with all 15 joints is kept; one that lacks a joint (the recording
//     began or ended within a frame, a joint not sent) is dropped, counted in
//     SkeletonReadStats::frames_dropped with one warning per bag naming the first. A frame's time
//     is its first joint's header stamp; frames are sorted by it (the bag's receive order may
//     differ), frame_number = the frame's index in the bag's order. A frame whose stamp equals
//     the previous one's (sent twice, or on a second transform topic) is kept once, the others
//     counted as dropped with a warning. A stamp of 0 (unset) is a DataError;
//   * sequences: a gap of more than 1 s and 10 frame periods ends a track's sequence (tracking
//     was lost; the tracker may give the number to the next person); the next is
//     `<id>_part2`, `<id>_part3`, ...;
//   * axes: the parent frame decides them, by ROS's conventions (REP 103): an `*_optical_frame`
//     has x right, y down, z forward; any other frame is a body frame, x forward, y left, z up.
//     Positions become the coordinates NITE itself reports, and CAD-60's files hold (x to the
//     camera's right, y up, z forward, mm; up_hint (0, 1, 0) as for the data sets): for a body
//     frame (x, y, z) -> 1000 (-y, z, x), which undoes openni_tracker's change of frame exactly
//     (it publishes NITE's (X, Y, Z) as (Z, -X, Y) / 1000); for an optical frame
//     (x, y, z) -> 1000 (x, -y, z). Every joint of a track must have the same parent frame
//     (DataError naming topic and message otherwise);
//   * left and right are the tracker's names (NITE's are the person's own sides, as the model's);
//     confidences are 1 (a transform has none), rotations are not kept.
// Errors: a bag without a transform topic, or whose transform topics hold no joint frame, or no
// whole frame, is a DataError naming the bag and listing what it has (its topics, or the child
// frames seen); a message rosbag cannot read names the topic and message index.
#include <string>
#include <string_view>
#include <vector>

#include "hsm/geometry/skeleton.h"
#include "hsm/io/rosbag.h"
#include "hsm/io/skeleton_reader.h"

namespace hsm::io {

// Turns a stream of transforms (in the bag's order) into skeleton tracks, by the rules above;
// separate from the bag so the rules can be tested on transforms alone.
class TransformSkeletons {
 public:
  // `path`: the bag (source of the sequences; its stem starts their ids).
  explicit TransformSkeletons(std::string path);
  ~TransformSkeletons();
  TransformSkeletons(const TransformSkeletons&) = delete;
  TransformSkeletons& operator=(const TransformSkeletons&) = delete;
  // One transform of message `message` of `topic` (both name it in errors and the
  // dropped-frame warning). Returns whether it was a joint.
  bool Add(const BagTransform& t, const std::string& topic, long message);
  // The tracks (DataError when there is none: no joint frame, or no whole frame). Adds the kept
  // and dropped frames and the warning to *stats (stats == nullptr: the warning is logged).
  std::vector<geometry::SkeletonSequence> Finish(SkeletonReadStats* stats);

 private:
  struct Track;
  Track& TrackOf(int user, std::string_view prefix, const std::string& parent,
                 const std::string& topic, long message);
  std::string PeriodText() const;  // "; frame period 0.033 s", or "" when none was measured
  // Track t's joints grouped into frames (rule above); partial frames counted in dropped_.
  void GroupFrames(Track* t);
  std::string path_;
  std::string Where(const std::string& topic, long message) const;  // "<bag>: topic /x message 3"
  std::vector<Track> tracks_;
  std::vector<std::string> topics_;          // the topics seen, once each
  std::vector<std::string> other_children_;  // the first few non-joint child frames seen
  long dropped_ = 0, split_by_repeat_ = 0, split_by_time_ = 0, samples_ = 0;
  std::string first_dropped_;
};

// Reads a bag's skeleton tracks (format above).
std::vector<geometry::SkeletonSequence> ReadBagSkeletons(const std::string& path,
                                                         SkeletonReadStats* stats);

}  // namespace hsm::io
