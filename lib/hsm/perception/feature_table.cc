#include "hsm/perception/feature_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string_view>
#include <unordered_map>

#include "hsm/core/error.h"
#include "hsm/core/file.h"

namespace hsm::perception {
namespace {

// The tables of hsm before the body columns (still read: their body values are 0, legs unseen).
constexpr std::string_view kHeaderV1 =
    "sequence,person,activity,frame,time_s,valid,posture,head_height_mm,left_r_mm,"
    "left_polar_deg,left_azimuth_deg,right_r_mm,right_polar_deg,right_azimuth_deg,"
    "head_lean_deg,back_lean_deg,speed_mm_s";
constexpr int kColumnsV1 = 17;
constexpr std::string_view kBodyColumns =
    ",legs_seen,thigh_angle_deg,hip_height_ratio,shoulder_width_mm,trunk_mm,arm_mm,"
    "body_scale_mm";
constexpr int kColumns = kColumnsV1 + 7;

void CheckName(const std::string& s, const char* what, const std::string& seq) {
  HSM_CHECK(s.find_first_of(",\"\r\n") == std::string::npos, DataError, "feature table: ", what,
            " '", s, "' of sequence '", seq, "' contains a comma, quote or line break");
}

// Features with 9 significant digits; times with 17 (absolute Unix times need them).
void AppendNumber(std::string* out, double v, int digits = 9) {
  char buf[40];
  const int n = std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  out->append(buf, n);
}

// "path:line: " for messages, formatted only when a check fails.
struct Loc {
  const std::string& path;
  long line;
};
std::ostream& operator<<(std::ostream& os, const Loc& l) { return os << Where(l.path, l.line); }

double ParseDouble(std::string_view f, const Loc& where, const char* column) {
  double v = 0;
  const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
  HSM_CHECK(r.ec == std::errc() && r.ptr == f.data() + f.size() && std::isfinite(v), DataError,
            where, column, " '", f, "' is not a finite number");
  return v;
}

}  // namespace

void FeatureTable::Add(const FeatureSequenceInfo& info, const std::vector<long>& frames,
                       const std::vector<double>& time_s,
                       const std::vector<SkeletonFeatures>& features) {
  HSM_CHECK(frames.size() == features.size() && time_s.size() == features.size(), DataError,
            "feature table: sequence '", info.id, "' has ", features.size(), " feature rows, ",
            frames.size(), " frame numbers and ", time_s.size(), " timestamps");
  const int idx = static_cast<int>(sequences.size());
  sequences.push_back(info);
  for (size_t i = 0; i < features.size(); ++i)
    rows.push_back(FeatureRow{idx, frames[i], time_s[i], features[i]});
}

void TableFeatureVector(const FeatureTable& t, int row, FeatureSet set, double r_split_mm,
                        double window_s, std::span<double> out) {
  HSM_CHECK(row >= 0 && static_cast<size_t>(row) < t.rows.size(), UsageError, "feature table: row ",
            row, " out of range (", t.rows.size(), " rows)");
  const FeatureRow& r = t.rows[row];
  if (IsPerFrame(set)) {
    FeatureVector(r.features, set, r_split_mm, out);
    return;
  }
  HSM_CHECK(std::isfinite(window_s) && window_s > 0, UsageError, "the ", FeatureSetName(set),
            " feature set needs a window > 0 s (got ", window_s, ")");
  HSM_CHECK(set != FeatureSet::kBody || t.body_columns, DataError,
            "the body feature set needs a feature table with the body columns (body_scale_mm, "
            "...): extract it again with this hsm");
  HSM_CHECK(out.size() >= static_cast<size_t>(FeatureDim(set)), UsageError,
            "feature vector: ", out.size(), " values for the ", FeatureDim(set), " of ",
            FeatureSetName(set));
  constexpr int kFrame = kThesisFeatureCount;  // the row's own kCartesian values
  constexpr int kHand = 6;                     // hand coordinates: left xyz, right xyz
  FeatureVector(r.features, FeatureSet::kCartesian, r_split_mm, out.first(kFrame));
  double lo[kHand], hi[kHand];
  std::copy(out.begin(), out.begin() + kHand, lo);
  std::copy(out.begin(), out.begin() + kHand, hi);
  double speed_sum = r.features.speed_mm_s;
  int n = 1;
  double past[kFrame];
  for (int j = row - 1; j >= 0; --j) {
    const FeatureRow& q = t.rows[j];
    if (q.sequence != r.sequence || r.time_s - q.time_s > window_s) break;
    if (!q.features.valid) continue;
    FeatureVector(q.features, FeatureSet::kCartesian, r_split_mm, past);
    for (int c = 0; c < kHand; ++c) {
      lo[c] = std::min(lo[c], past[c]);
      hi[c] = std::max(hi[c], past[c]);
    }
    speed_sum += q.features.speed_mm_s;
    ++n;
  }
  for (int c = 0; c < kHand; ++c) {
    out[kFrame + 2 * c] = lo[c];
    out[kFrame + 2 * c + 1] = hi[c];
  }
  out[kFrame + 2 * kHand] = speed_sum / n;
  if (set == FeatureSet::kBody) {
    const double scale = r.features.body_scale_mm > 0 ? r.features.body_scale_mm : kNominalArmMm;
    for (int c = 0; c < kHand; ++c) out[c] /= scale;
    out[kFrame - 1] /= scale;  // speed
    for (int c = kFrame; c <= kFrame + 2 * kHand; ++c) out[c] /= scale;
  }
}

void WriteFeatureTable(const std::string& path, const FeatureTable& t) {
  for (const auto& s : t.sequences) {
    HSM_CHECK(!s.id.empty(), DataError, "feature table: a sequence has an empty id");
    CheckName(s.id, "id", s.id);
    CheckName(s.person, "person", s.id);
    CheckName(s.activity, "activity", s.id);
  }
  std::string out;
  out.reserve(64 + t.rows.size() * 160);
  out += kHeaderV1;
  out += kBodyColumns;
  out += '\n';
  for (const FeatureRow& r : t.rows) {
    const FeatureSequenceInfo& s = t.sequences.at(r.sequence);
    const SkeletonFeatures& f = r.features;
    out += s.id;
    out += ',';
    out += s.person;
    out += ',';
    out += s.activity;
    out += ',';
    out += std::to_string(r.frame);
    out += ',';
    AppendNumber(&out, r.time_s, 17);
    out += f.valid ? ",1," : ",0,";
    out += PostureName(f.posture);
    const double v[] = {
        f.head_height_mm,  f.left_r_mm,         f.left_polar_deg, f.left_azimuth_deg, f.right_r_mm,
        f.right_polar_deg, f.right_azimuth_deg, f.head_lean_deg,  f.back_lean_deg,    f.speed_mm_s};
    const double body[] = {f.thigh_angle_deg, f.hip_height_ratio, f.shoulder_width_mm,
                           f.trunk_mm,        f.arm_mm,           f.body_scale_mm};
    for (double x : v) {
      HSM_CHECK(std::isfinite(x), DataError, "feature table: sequence '", s.id, "' frame ", r.frame,
                " has a non-finite feature");
      out += ',';
      AppendNumber(&out, x);
    }
    out += f.legs_seen ? ",1" : ",0";
    for (double x : body) {
      HSM_CHECK(std::isfinite(x), DataError, "feature table: sequence '", s.id, "' frame ", r.frame,
                " has a non-finite body value");
      out += ',';
      AppendNumber(&out, x);
    }
    out += '\n';
  }
  AtomicWriteFile(path, out);
}

FeatureTable ReadFeatureTable(const std::string& path) {
  const std::string text = ReadTextFile(path);
  FeatureTable t;
  std::unordered_map<std::string, int> seen;
  t.rows.reserve(static_cast<size_t>(std::count(text.begin(), text.end(), '\n')));
  std::string_view rest(text);
  long line = 0;
  std::string_view cols[kColumns];
  int columns = kColumns;  // of this file: kColumnsV1 for a table without the body columns
  int current = -1;
  while (!rest.empty()) {
    const size_t nl = rest.find('\n');
    std::string_view ln = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
    ++line;
    if (!ln.empty() && ln.back() == '\r') ln.remove_suffix(1);
    const Loc where{path, line};
    if (line == 1) {
      const bool v1 = ln == kHeaderV1;
      HSM_CHECK(v1 || (ln.starts_with(kHeaderV1) && ln.substr(kHeaderV1.size()) == kBodyColumns),
                DataError, where, "not an hsm skeleton feature table (expected the header '",
                kHeaderV1, kBodyColumns, "')");
      if (v1) columns = kColumnsV1;
      t.body_columns = !v1;
      continue;
    }
    if (ln.empty()) continue;
    int n = 0;
    size_t start = 0;
    while (true) {
      const size_t c = ln.find(',', start);
      HSM_CHECK(n < columns, DataError, where, "more than ", columns, " columns");
      cols[n++] = ln.substr(start, c == std::string_view::npos ? ln.npos : c - start);
      if (c == std::string_view::npos) break;
      start = c + 1;
    }
    HSM_CHECK(n == columns, DataError, where, n, " columns, expected ", columns);
    HSM_CHECK(!cols[0].empty(), DataError, where, "empty sequence id");
    if (current < 0 || t.sequences[current].id != cols[0]) {
      const std::string id(cols[0]);
      HSM_CHECK(!seen.count(id), DataError, where, "rows of sequence '", id,
                "' are not contiguous");
      current = static_cast<int>(t.sequences.size());
      seen[id] = current;
      t.sequences.push_back({id, std::string(cols[1]), std::string(cols[2])});
    } else {
      HSM_CHECK(t.sequences[current].person == cols[1] && t.sequences[current].activity == cols[2],
                DataError, where, "sequence '", cols[0], "' changes its person or activity");
    }
    FeatureRow r;
    r.sequence = current;
    long frame = 0;
    const auto fr = std::from_chars(cols[3].data(), cols[3].data() + cols[3].size(), frame);
    HSM_CHECK(fr.ec == std::errc() && fr.ptr == cols[3].data() + cols[3].size(), DataError, where,
              "frame '", cols[3], "' is not an integer");
    r.frame = frame;
    r.time_s = ParseDouble(cols[4], where, "time_s");
    if (!t.rows.empty() && t.rows.back().sequence == current)
      HSM_CHECK(r.time_s >= t.rows.back().time_s, DataError, where, "time_s ", r.time_s,
                " goes backwards within sequence '", cols[0], "'");
    HSM_CHECK(cols[5] == "0" || cols[5] == "1", DataError, where, "valid must be 0 or 1, not '",
              cols[5], "'");
    SkeletonFeatures& f = r.features;
    f.valid = cols[5] == "1";
    if (cols[6] == "sitting") {
      f.posture = Posture::kSitting;
    } else {
      HSM_CHECK(cols[6] == "standing", DataError, where,
                "posture must be sitting or standing, not '", cols[6], "'");
      f.posture = Posture::kStanding;
    }
    static const char* kNames[] = {
        "head_height_mm",  "left_r_mm",         "left_polar_deg", "left_azimuth_deg", "right_r_mm",
        "right_polar_deg", "right_azimuth_deg", "head_lean_deg",  "back_lean_deg",    "speed_mm_s"};
    double* dst[] = {&f.head_height_mm,    &f.left_r_mm,     &f.left_polar_deg,
                     &f.left_azimuth_deg,  &f.right_r_mm,    &f.right_polar_deg,
                     &f.right_azimuth_deg, &f.head_lean_deg, &f.back_lean_deg,
                     &f.speed_mm_s};
    for (int k = 0; k < 10; ++k) *dst[k] = ParseDouble(cols[7 + k], where, kNames[k]);
    if (columns == kColumns) {
      HSM_CHECK(cols[17] == "0" || cols[17] == "1", DataError, where,
                "legs_seen must be 0 or 1, not '", cols[17], "'");
      f.legs_seen = cols[17] == "1";
      static const char* kBodyNames[] = {"thigh_angle_deg", "hip_height_ratio", "shoulder_width_mm",
                                         "trunk_mm",        "arm_mm",           "body_scale_mm"};
      double* body[] = {&f.thigh_angle_deg, &f.hip_height_ratio, &f.shoulder_width_mm,
                        &f.trunk_mm,        &f.arm_mm,           &f.body_scale_mm};
      for (int k = 0; k < 6; ++k) *body[k] = ParseDouble(cols[18 + k], where, kBodyNames[k]);
    }
    t.rows.push_back(r);
  }
  HSM_CHECK(line >= 1, DataError, Where(path), "empty file (expected the feature table header)");
  HSM_CHECK(!t.rows.empty(), DataError, Where(path), "no feature rows");
  return t;
}

}  // namespace hsm::perception
