#pragma once
// Scene evidence about a person's context from the people and objects around them (thesis §2.3.3,
// §2.5): for each person p, over the nearby region NR(p, R) (eq. 2.1: within R and in line of
// sight through the occupancy grid, when one is given),
//   H.mprox   mean proximity of the people in NR (eq. 2.14, the person included),
//   H.ord     orderliness C(N_ppl, 2) / N_line of the people in NR (eq. 2.15),
//   H.maxprox (hsm) the person's own highest proximity to another person in NR: the inner term
//             of eq. 2.14 for this person. mprox describes the region, so everyone near a
//             conversation shares it; maxprox tells the person in it from the one beside it.
//   L.<class> for each object class, the sum over its instances in NR of the highest proximity
//             of a person in NR to it (eq. 2.12; eq. 2.3 for an object with a facing direction,
//             eq. 2.4 without).
// These are the scalar evidence values C that eq. 2.5 turns into P(E | C) (`hsm fit-logistic`,
// `hsm map-replay`).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/geometry/line_cover.h"
#include "hsm/geometry/proximity.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/perception/evidence_model.h"

namespace hsm::perception {

struct HumanEvidenceOptions {
  geometry::ProximityOptions proximity;
  geometry::LineCoverOptions line_cover;
  // R of eq. 2.1 for H and L, metres (> 0; inf: everyone). 1.5 m: on the group data sets the mean
  // proximity over 1.5 m tells social from not-social (held-out log-likelihood); over 3 m, where
  // everyone near a conversation shares it, it does not.
  double nearby_radius_m = 1.5;
  bool unknown_blocks = false;  // unknown map cells block line of sight
  // An object stands on furniture the map marks as an obstacle: the obstacle cells under it, up
  // to this far from it, do not hide it (grid::LineOfSightToObject). 0.8 m: the deepest desk of
  // EN 527, so an object anywhere on a desk is seen from the desk's front.
  double object_support_m = 0.8;
  std::string mprox_source = "H.mprox";  // evidence source names written to the log
  std::string ord_source = "H.ord";
  std::string maxprox_source = "H.maxprox";
  std::string object_source_prefix = "L.";
  void Check() const;  // ConfigError naming the bad field
  Json ToJson() const;
};

struct ScenePerson {
  std::string id;
  double x = 0, y = 0;          // metres, map frame
  std::optional<double> theta;  // radians
};

struct SceneObject {
  std::string cls;              // object class (Table 2-1), e.g. "monitor"
  double x = 0, y = 0;          // metres
  std::optional<double> theta;  // facing direction (e.g. a screen's normal); absent: eq. 2.4
};

struct PersonEvidence {
  int nearby = 0;       // N_ppl: people in NR, the person included
  double mprox = 0;     // eq. 2.14
  double max_prox = 0;  // max over the others in NR of prox(person, other); 0 when alone
  int lines = 0;        // N_line
  bool exact = true;    // N_line is the minimum (see geometry::MinLineCover)
  double ord = 0;       // eq. 2.15
  std::map<std::string, double> objects;  // class -> L_i of eq. 2.12 (every class of the scene)
};

// Evidence for every person of one frame, in input order. `occupancy` may be null (open space).
// DataError on a non-finite position or heading, or two people with the same non-empty id.
std::vector<PersonEvidence> ComputeHumanEvidence(const std::vector<ScenePerson>& people,
                                                 const std::vector<SceneObject>& objects,
                                                 const grid::OccupancyGrid* occupancy,
                                                 const HumanEvidenceOptions& o);

// Thesis Table 2-1: which contexts each object class relates to, and a default eq. 2.5 model per
// class (slope w on related contexts, 0 elsewhere, threshold b) until `hsm fit-logistic` fits one.
struct ObjectContextTable {
  struct Entry {
    std::vector<std::string> contexts;  // related contexts (may be empty: N/A)
    bool oriented = false;              // the object has a facing direction (eq. 2.3 vs 2.4)
    // What detectors call it: categories of a recognition model (hsm train objects) or the
    // plane rules ("table") that mean this class.
    std::vector<std::string> detected_as = {};
  };
  std::map<std::string, Entry> classes;  // empty: any class is accepted, none has a model
  double slope = 4.0;                    // w_e of related contexts
  double threshold = 0.5;  // b_e: L_i where related and unrelated contexts are equally likely
  // The eq. 2.5 model of every class, sources named prefix + class. ConfigError on a context
  // outside `labels`.
  LogisticModel ToLogistic(const LabelSet& labels, const std::string& prefix) const;
  // The class a detected category means: the category itself when the table has it, else the
  // class whose detected_as lists it; nullopt when none does.
  std::optional<std::string> ClassOf(const std::string& detected) const;
  // Table 2-1 itself (configs/human-evidence.yaml holds the same): desks, monitors, ... ->
  // concentrating, tired; sofa, drink -> relaxed, social; fruit -> relaxed. Detected as: a desk
  // is the plane rules' "table"; fruit an apple or a banana; a drink a can, cup, mug or bottle.
  static ObjectContextTable Thesis();
};

// Reads `object_contexts:` {slope, threshold, classes: {name: {contexts: [...], oriented,
// detected_as: [...]}}}; ConfigError when a detected category is listed under two classes.
ObjectContextTable ReadObjectContextTable(const Config& c);

// Options from a config's `human_evidence:` section (every key optional; unknown keys are
// errors): nearby_radius_m, unknown_blocks, proximity {sigma_d_m, sigma_a_rad},
// line_cover {tolerance_m, exact_max_people, node_limit}, sources {mprox, ord, maxprox,
// object_prefix}.
HumanEvidenceOptions ReadHumanEvidenceOptions(const Config& c);

}  // namespace hsm::perception
