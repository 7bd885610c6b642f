#pragma once
// Conversational-group (F-formation) detection from one frame of people seen from above
// (positions in metres, orientations in radians, e.g. io::GroupFrame::people).
//
// Methods (GroupDetectionOptions::method):
//
//   kProximity  the thesis' proximity index (eq. 2.3, geometry::Proximity): people i and j are
//               linked when prox(p_i, p_j) >= proximity_threshold; groups are the connected
//               components with >= 2 members. Simple, but transitive: a chain of pairwise links
//               becomes one group, and it ignores the shared o-space that defines an
//               F-formation.
//
//   kOspace     o-space voting with a minimum-description-length prior, after GCFF (Setti,
//               Russell, Bassetti, Cristani, "F-formation detection: individuating
//               free-standing conversational groups in images", PLoS One 2015). Each person i
//               votes for an o-space centre `stride_m` in front of them,
//               v_i = p_i + stride (cos theta_i, sin theta_i). A partition of the people into
//               groups (singletons included) costs
//                 E = sum over groups G of [ mdl(G) + sum_{i in G} |v_i - c_G|^2 + vis(G) ],
//               c_G = the mean of the members' votes (the centre that minimises the scatter).
//               A singleton costs mdl alone, so two people join when their votes are closer
//               than about sqrt(2 mdl). The partition minimising E is found by a
//               deterministic local search (from singletons, apply the best of: merging two
//               groups, moving one person to another group or out alone, while E falls); GCFF
//               uses graph cuts over candidate centres for the same energy. During development
//               an exhaustive search over partitions (frames of up to 14 people, this energy
//               without the facing constraint) matched it within 0.005 in F1 at T = 2/3 on
//               every sequence but Coffee Break seq1 (0.746 against 0.735), at 30 times the
//               run time.
//               vis(G): GCFF's visibility constraint as a fixed penalty: visibility_cost_m2 for
//               each member whose line of sight to c_G passes within body_radius_m of another
//               person of the frame standing between them (0 = off).
//               Facing constraint (hsm's addition): a group in which a member's heading is more
//               than max_heading_offset_rad (3 pi / 4) from the direction to c_G is not an
//               F-formation (Kendon: every member faces the shared o-space); 3 pi / 4 allows
//               pi / 2 for a member at the side of the o-space plus the pi / 4 of the data
//               sets' heading quantisation. Without it the crowding prior below groups two
//               people standing back to back in an empty room, which the annotations of GDet
//               (noisy headings) would reward: under cross-validation the constraint costs
//               0.01 (T = 2/3) to 0.02 (T = 1) in pooled held-out F1, a price paid for the
//               definition.
//               Crowding-adaptive prior (hsm's addition): mdl(G) = mdl_m2 (k_ref / n)^gamma,
//               n = the number of people of the frame within crowding_radius_m of the group's
//               centre (of a singleton's vote), at least 2; k_ref = crowding_reference_people,
//               gamma = crowding_exponent (0 = GCFF's constant mdl). Where few people are
//               around, forming a group is cheap (few alternatives explain the arrangement);
//               in a crowd, a group must fit better. GCFF's authors tuned mdl per sequence
//               (0.6 to 9 m^2 for these sets, larger in the sparse GDet scenes); the prior lets
//               one parameter set serve sparse and crowded scenes, and it wins under
//               leave-one-set-out cross-validation (eval/group_eval.h).
//
//               Temporal prior (hsm's addition, beyond the thesis): people keep their ids over a
//               sequence, and groups last. Detecting frame t, each pair that the detector grouped
//               at frame t - 1 (the previous frame of the sequence, annotated or not) lowers the
//               cost of a group holding both by temporal_bonus_m2 (E gains -bonus per kept
//               pair). Causal: only the past detections are used, never the ground truth. It
//               cannot keep an invalid group (the facing constraint stays), and a clear change
//               of the scene overrides it. Under leave-one-set-out CV it raises the pooled
//               held-out F1 at T = 1 from 0.522 to 0.581 (T = 2/3: 0.762 to 0.755; Coffee Break
//               and Synthetic gain, GDet, sampled every 1 to 2 s, loses under the parameters
//               the other two sets choose for it).
//
// Defaults are the parameters chosen by eval::RunGroupCrossValidation on all three data sets
// (Coffee Break, GDet, Synthetic): the o-space method, and for the proximity fields the
// baseline's own choice.
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/geometry/proximity.h"
#include "hsm/io/group_dataset.h"

namespace hsm::perception {

enum class GroupMethod { kProximity, kOspace };
std::string_view GroupMethodName(GroupMethod m);  // "proximity", "ospace"
// "proximity" or "ospace"; ConfigError listing the choices otherwise.
GroupMethod ParseGroupMethod(std::string_view name);

struct GroupDetectionOptions {
  GroupMethod method = GroupMethod::kOspace;

  // kProximity.
  // sigma_d_m (metres), sigma_a_rad (radians) of eq. 2.3: 1 m and pi (the angular terms weigh
  // little: the data sets' orientations are coarse and noisy).
  geometry::ProximityOptions proximity{1.0, std::numbers::pi};
  double proximity_threshold = 0.5;  // link when prox >= this, in (0, 1]

  // kOspace.
  double stride_m = 0.4;                 // person to o-space centre, metres (> 0)
  double mdl_m2 = 0.8;                   // cost of one group (or singleton), m^2 (> 0)
  double crowding_exponent = 2.0;        // gamma of the crowding prior (>= 0; 0 = off)
  double crowding_radius_m = 4.0;        // people counted around a centre, metres (> 0)
  double crowding_reference_people = 8;  // k_ref: mdl(G) = mdl_m2 at this count (>= 1)
  double visibility_cost_m2 = 0.5;       // per occluded member, m^2 (>= 0; 0 = off)
  double body_radius_m = 0.2;            // occluder half-width, metres (> 0)
  // A group is invalid when a member's heading is further than this from the direction to the
  // group's centre, radians, in (0, pi] (pi = no constraint); 3 pi / 4 = facing away.
  double max_heading_offset_rad = 3 * std::numbers::pi / 4;
  int max_moves = 1000;  // local-search moves per frame (> 0)
  // Temporal prior (hsm's addition, DetectGroupsSequence): when detecting a frame, every pair of
  // people whom the detector put in one group in the previous frame of the sequence lowers the
  // cost of a group holding both by this much, m^2 (>= 0; 0 = off, frames independent). Only
  // DetectGroups with `previous` / DetectGroupsSequence use it; single-frame DetectGroups
  // behaves as for the first frame of a sequence.
  double temporal_bonus_m2 = 0.4;
  // Heading smoothing (hsm's, GroupSequenceDetector / DetectGroupsSequence only): each person's
  // heading is the circular mean over this many of their latest consecutive frames, this one
  // included (>= 1; 1 = the frame's own heading). A body-orientation tracker's headings are
  // noisy from frame to frame; the people of a conversation turn slowly. Single-frame
  // DetectGroups ignores it.
  int heading_smoothing_frames = 5;

  void Check() const;            // ConfigError naming the bad field and value
  Json ToJson() const;           // the fields of the chosen method (and "method")
  Json FullJson() const;         // every field, nested as in a config's group_detection section
  std::string Describe() const;  // one line, e.g. "ospace stride=0.6 m mdl=0.8 m2 ..."
};

// Groups of one frame: member ids, each group sorted, groups sorted by their first member.
using Groups = std::vector<std::vector<int>>;

// Detects the conversational groups (>= 2 members) among `people`. Ids must be distinct and
// poses finite (DataError otherwise); bad options: ConfigError. Deterministic, independent of
// the order of `people`; fewer than two people give no group.
Groups DetectGroups(std::span<const io::GroupPerson> people, const GroupDetectionOptions& options);

// The same with the temporal prior: `previous` = the groups detected in the previous frame of
// the sequence (ids of people absent now are ignored; empty = none, as for the first frame).
// With temporal_bonus_m2 = 0, or the proximity method, `previous` is ignored.
Groups DetectGroups(std::span<const io::GroupPerson> people, const GroupDetectionOptions& options,
                    const Groups& previous);

// Frame-by-frame detection along one sequence with the temporal prior: Next(people) is
// DetectGroups(people with their smoothed headings, options, the groups Next returned last).
// When a frame's (smoothed) people repeat those of the last frame solved exactly (ids,
// positions, headings) and the prior is the one that frame was solved with, its result is
// returned without solving again -- the same output, and most frames of a tracker that updates
// slower than the camera cost nothing.
class GroupSequenceDetector {
 public:
  explicit GroupSequenceDetector(const GroupDetectionOptions& options);
  const Groups& Next(std::span<const io::GroupPerson> people);
  long solved() const { return solved_; }  // frames solved (the others reused)
  long reused() const { return reused_; }

 private:
  GroupDetectionOptions options_;
  std::vector<io::GroupPerson> people_;  // of the last frame solved
  Groups prior_;                         // the prior that frame was solved with
  Groups last_;                          // its result
  bool started_ = false;
  long solved_ = 0, reused_ = 0;
  // Heading smoothing: each present person's latest headings (at most heading_smoothing_frames),
  // the frame before's raw people, and for how many frames in a row they have not changed.
  struct Track {
    std::vector<std::pair<double, double>> window;  // (sin, cos) of the latest headings
    long seen = 0;                                  // the last frame the person was in
  };
  std::unordered_map<int, Track> headings_;
  long frame_ = 0;
  std::vector<io::GroupPerson> raw_;
  long unchanged_ = 0;
};

// True when two frames hold the same people in the same order with the same poses.
bool SamePeople(std::span<const io::GroupPerson> a, std::span<const io::GroupPerson> b);

// Every frame of `seq` in order (annotated or not), causally: frame k sees the groups detected in
// frame k - 1 (DetectGroups with `previous`), never later frames. One Groups per frame.
// `frames` limits the work to the first `frames` frames (-1 = all; the result then has that
// many entries).
std::vector<Groups> DetectGroupsSequence(const io::GroupSequence& seq,
                                         const GroupDetectionOptions& options, long frames = -1);

// Reads a config's group_detection section: method (proximity or ospace), proximity
// {sigma_d_m, sigma_a_rad}, proximity_threshold, stride_m, mdl_m2, crowding_exponent,
// crowding_radius_m, crowding_reference_people, visibility_cost_m2, body_radius_m,
// max_heading_offset_rad, max_moves, temporal_bonus_m2; absent keys keep their defaults. Checks
// the result (ConfigError).
GroupDetectionOptions ReadGroupDetectionOptions(const Config& c);

}  // namespace hsm::perception
