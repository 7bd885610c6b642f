#pragma once
// The per-frame skeleton feature table that `hsm extract skeleton` writes and `hsm train
// skeleton` / `hsm classify` read: a CSV file with one header row and one row per frame
//
//   sequence,person,activity,frame,time_s,valid,posture,head_height_mm,
//   left_r_mm,left_polar_deg,left_azimuth_deg,right_r_mm,right_polar_deg,right_azimuth_deg,
//   head_lean_deg,back_lean_deg,speed_mm_s,legs_seen,thigh_angle_deg,hip_height_ratio,
//   shoulder_width_mm,trunk_mm,arm_mm,body_scale_mm
//
// (tables written before the last seven columns existed are still read; their body values are 0
// and legs_seen 0)
// (valid 0/1; posture "sitting" / "standing"; features with 9 significant digits, time_s with
// 17), so it loads
// directly into a spreadsheet or pandas. time_s is absolute seconds when the source has
// timestamps (hsm skeleton logs), else seconds from the sequence's start. Rows of one sequence are
// contiguous and in frame order. Sequence, person and activity names may not contain commas, quotes
// or line breaks.
#include <span>
#include <string>
#include <vector>

#include "hsm/perception/skeleton_features.h"

namespace hsm::perception {

struct FeatureRow {
  int sequence = 0;  // index into FeatureTable::sequences
  long frame = 0;
  double time_s = 0;  // seconds (see above)
  SkeletonFeatures features;
};

struct FeatureSequenceInfo {
  std::string id, person, activity;
};

struct FeatureTable {
  std::vector<FeatureSequenceInfo> sequences;
  std::vector<FeatureRow> rows;
  bool body_columns = true;  // false: read from a table without them (their values are 0)
  // Appends one sequence's rows.
  void Add(const FeatureSequenceInfo& info, const std::vector<long>& frames,
           const std::vector<double>& time_s, const std::vector<SkeletonFeatures>& features);
};

// The feature vector (FeatureDim(set) values, perception/skeleton_features.h) of t.rows[row].
// Per-frame sets: FeatureVector of the row's features. kWindowed: the row's kCartesian values,
// then over the rows of the same sequence with time in [time_s - window_s, time_s] -- the row
// itself, whether valid or not, and the earlier valid rows; never rows of another sequence nor
// later ones -- the min and max of each hand coordinate and the mean speed. window_s (> 0) is
// read by kWindowed and kBody only. kBody: kWindowed's values with the hand coordinates, their
// ranges and the speeds divided by the row's body_scale_mm (kNominalArmMm when the row has
// none yet: its elbows were never confident); DataError for a table without the body columns.
// The arm length assumed when a sequence has not yet shown one (an adult's, shoulder to hand).
inline constexpr double kNominalArmMm = 580;
void TableFeatureVector(const FeatureTable& t, int row, FeatureSet set, double r_split_mm,
                        double window_s, std::span<double> out);

// Atomic write (temporary file + rename).
void WriteFeatureTable(const std::string& path, const FeatureTable& table);
// Strict read: the header must be exactly the one above; every error names file and line.
FeatureTable ReadFeatureTable(const std::string& path);

}  // namespace hsm::perception
