#include "hsm/perception/skeleton_features.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <queue>

#include "hsm/core/error.h"

namespace hsm::perception {
namespace {

using Eigen::Vector3d;
using geometry::Joint;
using geometry::Skeleton;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// The joints a frame's features read.
constexpr Joint kUsedJoints[] = {Joint::kHead,         Joint::kNeck,     Joint::kTorso,
                                 Joint::kLeftShoulder, Joint::kLeftHand, Joint::kRightShoulder,
                                 Joint::kRightHand,    Joint::kLeftFoot, Joint::kRightFoot};
// The elbows (arm length, the body's scale) are read too: a frame with unconfident elbows keeps
// its thesis features, and its arm length is 0 and does not enter the body scale.

// (r, θp, θa) of `d` (hand minus origin) in the body frame (v1 left, v2 forward, v3 up).
void HandSpherical(const Vector3d& d, const Vector3d& v1, const Vector3d& v2, const Vector3d& v3,
                   double* r, double* polar, double* azimuth) {
  const double x = d.dot(v1), y = d.dot(v2), z = d.dot(v3);
  *r = d.norm();
  double p = std::atan2(y, x) * kRadToDeg;
  if (p < 0) p += 360.0;
  if (p >= 360.0) p -= 360.0;
  *polar = p;
  *azimuth = *r > 0 ? std::asin(std::clamp(z / *r, -1.0, 1.0)) * kRadToDeg : 0.0;
}

int Bin(double v, double lo, double width, int n) {
  const int b = static_cast<int>(std::floor((v - lo) / width));
  return std::clamp(b, 0, n - 1);
}

}  // namespace

std::string_view PostureName(Posture p) { return p == Posture::kSitting ? "sitting" : "standing"; }

FeatureSet ParseFeatureSet(std::string_view name) {
  if (name == "thesis") return FeatureSet::kThesis;
  if (name == "quantised") return FeatureSet::kQuantised;
  if (name == "cartesian") return FeatureSet::kCartesian;
  if (name == "windowed") return FeatureSet::kWindowed;
  if (name == "body") return FeatureSet::kBody;
  throw UsageError(internal::Concat("unknown feature set '", name,
                                    "' (expected thesis, quantised, cartesian, windowed or body)"));
}

std::string_view FeatureSetName(FeatureSet f) {
  switch (f) {
    case FeatureSet::kThesis:
      return "thesis";
    case FeatureSet::kQuantised:
      return "quantised";
    case FeatureSet::kCartesian:
      return "cartesian";
    case FeatureSet::kWindowed:
      return "windowed";
    case FeatureSet::kBody:
      return "body";
  }
  return "?";
}

void SkeletonFeatureOptions::Check() const {
  HSM_CHECK(std::isfinite(speed_window_s) && speed_window_s > 0, ConfigError,
            "skeleton_features.speed_window_s must be > 0 (got ", speed_window_s, ")");
  HSM_CHECK(std::isfinite(sitting_head_height_mm) && sitting_head_height_mm > 0, ConfigError,
            "skeleton_features.sitting_head_height_mm must be > 0 (got ", sitting_head_height_mm,
            ")");
  HSM_CHECK(std::isfinite(sitting_thigh_angle_deg) && sitting_thigh_angle_deg > 0 &&
                sitting_thigh_angle_deg < 180,
            ConfigError, "skeleton_features.sitting_thigh_angle_deg must be in (0, 180) (got ",
            sitting_thigh_angle_deg, ")");
  HSM_CHECK(up_max_tilt_deg > 0 && up_max_tilt_deg <= 90, ConfigError,
            "skeleton_features.up_max_tilt_deg must be in (0, 90] (got ", up_max_tilt_deg, ")");
  HSM_CHECK(min_confidence >= 0 && min_confidence <= 1, ConfigError,
            "skeleton_features.min_confidence must be in [0, 1] (got ", min_confidence, ")");
  HSM_CHECK(std::isfinite(r_split_mm) && r_split_mm > 0, ConfigError,
            "skeleton_features.r_split_mm must be > 0 (got ", r_split_mm, ")");
}

Json SkeletonFeatureOptions::ToJson() const {
  return Json{{"speed_window_s", speed_window_s},
              {"sitting_head_height_mm", sitting_head_height_mm},
              {"posture_rule", posture_rule == PostureRule::kLegs ? "legs" : "head_height"},
              {"sitting_thigh_angle_deg", sitting_thigh_angle_deg},
              {"up", up == UpMode::kLegs ? "legs" : "hint"},
              {"up_max_tilt_deg", up_max_tilt_deg},
              {"min_confidence", min_confidence},
              {"r_split_mm", r_split_mm}};
}

SkeletonFeatureOptions ReadSkeletonFeatureOptions(const Config& c) {
  SkeletonFeatureOptions o;
  c.Get("speed_window_s", &o.speed_window_s);
  c.Get("sitting_head_height_mm", &o.sitting_head_height_mm);
  std::string rule;
  if (c.Get("posture_rule", &rule)) {
    if (rule == "legs") {
      o.posture_rule = PostureRule::kLegs;
    } else if (rule == "head_height") {
      o.posture_rule = PostureRule::kHeadHeight;
    } else {
      throw ConfigError(c.Where("posture_rule") + "must be legs or head_height (got '" + rule +
                        "')");
    }
  }
  c.Get("sitting_thigh_angle_deg", &o.sitting_thigh_angle_deg);
  std::string up;
  if (c.Get("up", &up)) {
    if (up == "hint") {
      o.up = UpMode::kHint;
    } else if (up == "legs") {
      o.up = UpMode::kLegs;
    } else {
      throw ConfigError(c.Where("up") + "must be hint or legs (got '" + up + "')");
    }
  }
  c.Get("up_max_tilt_deg", &o.up_max_tilt_deg);
  c.Get("min_confidence", &o.min_confidence);
  c.Get("r_split_mm", &o.r_split_mm);
  o.Check();
  return o;
}

int FeatureDim(FeatureSet set) {
  switch (set) {
    case FeatureSet::kThesis:
    case FeatureSet::kCartesian:
      return kThesisFeatureCount;
    case FeatureSet::kQuantised:
      return 31;
    case FeatureSet::kWindowed:
    case FeatureSet::kBody:
      return kThesisFeatureCount + 13;  // + min and max of 6 hand coordinates, mean speed
  }
  return 0;
}

bool IsPerFrame(FeatureSet set) { return set != FeatureSet::kWindowed && set != FeatureSet::kBody; }

std::vector<std::string> FeatureNames(FeatureSet set) {
  std::vector<std::string> n;
  if (set == FeatureSet::kThesis) {
    n = {"left_r_mm",         "left_polar_deg", "left_azimuth_deg", "right_r_mm", "right_polar_deg",
         "right_azimuth_deg", "head_lean_deg",  "back_lean_deg",    "speed_mm_s"};
    return n;
  }
  if (set == FeatureSet::kCartesian || set == FeatureSet::kWindowed) {
    n = {"left_x_mm",  "left_y_mm",     "left_z_mm",     "right_x_mm", "right_y_mm",
         "right_z_mm", "head_lean_deg", "back_lean_deg", "speed_mm_s"};
    if (set == FeatureSet::kWindowed) {
      for (int c = 0; c < 6; ++c) {
        const std::string base = n[c].substr(0, n[c].size() - 3);  // "left_x"
        n.push_back(base + "_min_mm");
        n.push_back(base + "_max_mm");
      }
      n.push_back("speed_mean_mm_s");
    }
    return n;
  }
  if (set == FeatureSet::kBody) {
    n = {"left_x_arm",  "left_y_arm",    "left_z_arm",    "right_x_arm", "right_y_arm",
         "right_z_arm", "head_lean_deg", "back_lean_deg", "speed_arm_s"};
    for (int c = 0; c < 6; ++c) {
      const std::string base = n[c].substr(0, n[c].size() - 4);  // "left_x"
      n.push_back(base + "_min_arm");
      n.push_back(base + "_max_arm");
    }
    n.push_back("speed_mean_arm_s");
    return n;
  }
  for (const char* hand : {"left", "right"}) {
    const std::string h = hand;
    n.push_back(h + "_r_near");
    n.push_back(h + "_r_far");
    for (int b = 0; b < 4; ++b) n.push_back(h + "_polar_bin" + std::to_string(b));
    for (int b = 0; b < 8; ++b) n.push_back(h + "_azimuth_bin" + std::to_string(b));
  }
  n.push_back("head_lean_deg");
  n.push_back("back_lean_deg");
  n.push_back("speed_mm_s");
  return n;
}

void FeatureVector(const SkeletonFeatures& f, FeatureSet set, double r_split_mm,
                   std::span<double> out) {
  HSM_CHECK(IsPerFrame(set), UsageError, "the ", FeatureSetName(set),
            " feature set needs the frame's sequence, not a single frame (use "
            "TableFeatureVector)");
  if (set == FeatureSet::kThesis) {
    const double v[kThesisFeatureCount] = {f.left_r_mm,     f.left_polar_deg,  f.left_azimuth_deg,
                                           f.right_r_mm,    f.right_polar_deg, f.right_azimuth_deg,
                                           f.head_lean_deg, f.back_lean_deg,   f.speed_mm_s};
    std::copy(v, v + kThesisFeatureCount, out.begin());
    return;
  }
  if (set == FeatureSet::kCartesian) {
    const double hands[2][3] = {{f.left_r_mm, f.left_polar_deg, f.left_azimuth_deg},
                                {f.right_r_mm, f.right_polar_deg, f.right_azimuth_deg}};
    constexpr double kDegToRad = std::numbers::pi / 180.0;
    for (int h = 0; h < 2; ++h) {
      const double r = hands[h][0], p = hands[h][1] * kDegToRad, a = hands[h][2] * kDegToRad;
      out[3 * h] = r * std::cos(a) * std::cos(p);
      out[3 * h + 1] = r * std::cos(a) * std::sin(p);
      out[3 * h + 2] = r * std::sin(a);
    }
    out[6] = f.head_lean_deg;
    out[7] = f.back_lean_deg;
    out[8] = f.speed_mm_s;
    return;
  }
  // §2.4.1: "r is quantized into 2 intervals, θp into 4 bins, and θa into 8 bins".
  std::fill(out.begin(), out.begin() + 28, 0.0);
  const double hands[2][3] = {{f.left_r_mm, f.left_polar_deg, f.left_azimuth_deg},
                              {f.right_r_mm, f.right_polar_deg, f.right_azimuth_deg}};
  for (int h = 0; h < 2; ++h) {
    double* o = out.data() + 14 * h;
    o[hands[h][0] < r_split_mm ? 0 : 1] = 1.0;
    o[2 + Bin(hands[h][1], 0.0, 90.0, 4)] = 1.0;
    o[6 + Bin(hands[h][2], -90.0, 22.5, 8)] = 1.0;
  }
  out[28] = f.head_lean_deg;
  out[29] = f.back_lean_deg;
  out[30] = f.speed_mm_s;
}

UpEstimate EstimateUp(const geometry::SkeletonSequence& seq, const SkeletonFeatureOptions& opt) {
  UpEstimate e;
  const Vector3d hint = seq.up_hint.norm() > 0 ? seq.up_hint.normalized() : Vector3d(0, 1, 0);
  e.up = hint;
  if (opt.up == UpMode::kHint) return e;
  Vector3d sum = Vector3d::Zero();
  int frames = 0;
  const double c = opt.min_confidence;
  for (const Skeleton& s : seq.frames) {
    if (s.Confidence(Joint::kLeftKnee) < c || s.Confidence(Joint::kLeftFoot) < c ||
        s.Confidence(Joint::kRightKnee) < c || s.Confidence(Joint::kRightFoot) < c)
      continue;
    const Vector3d l = s[Joint::kLeftKnee] - s[Joint::kLeftFoot];
    const Vector3d r = s[Joint::kRightKnee] - s[Joint::kRightFoot];
    if (l.norm() < 1e-6 || r.norm() < 1e-6) continue;
    sum += l.normalized() + r.normalized();
    ++frames;
  }
  if (frames < 3 || sum.norm() < 1e-9) {
    e.note = "fewer than 3 frames with confident knees and feet; using the data set's up";
    return e;
  }
  const Vector3d up = sum.normalized();
  const double tilt = std::acos(std::clamp(up.dot(hint), -1.0, 1.0)) * kRadToDeg;
  if (tilt > opt.up_max_tilt_deg) {
    e.note = internal::Concat("the legs point ", tilt, " deg away from the data set's up (more",
                              " than up_max_tilt_deg); using the data set's up");
    e.tilt_from_hint_deg = tilt;
    return e;
  }
  e.up = up;
  e.from_legs = true;
  e.tilt_from_hint_deg = tilt;
  return e;
}

Posture ClassifyPosture(const SkeletonFeatures& f, const SkeletonFeatureOptions& opt) {
  if (opt.posture_rule == PostureRule::kLegs && f.legs_seen)
    return f.thigh_angle_deg > opt.sitting_thigh_angle_deg ? Posture::kSitting : Posture::kStanding;
  return f.head_height_mm < opt.sitting_head_height_mm ? Posture::kSitting : Posture::kStanding;
}

SkeletonFeatures FrameFeatures(const Skeleton& s, const Vector3d& up,
                               const SkeletonFeatureOptions& opt) {
  SkeletonFeatures f;
  for (Joint j : kUsedJoints)
    if (s.Confidence(j) < opt.min_confidence) f.valid = false;

  const Vector3d& head = s[Joint::kHead];
  const Vector3d& neck = s[Joint::kNeck];
  const Vector3d& torso = s[Joint::kTorso];
  const Vector3d& ls = s[Joint::kLeftShoulder];
  const Vector3d& rs = s[Joint::kRightShoulder];

  // Body frame: v3 along the back, v1 along the shoulder line (to the left), v2 forward.
  Vector3d v3 = neck - torso;
  const double back_len = v3.norm();
  Vector3d v1 = ls - rs;
  if (back_len < 1e-6) {
    f.valid = false;
    v3 = up;
  } else {
    v3 /= back_len;
  }
  v1 -= v1.dot(v3) * v3;
  const double shoulder_len = v1.norm();
  if (shoulder_len < 1e-6) {
    f.valid = false;
    v1 = up.unitOrthogonal();
    v1 -= v1.dot(v3) * v3;
    v1.normalize();
  } else {
    v1 /= shoulder_len;
  }
  const Vector3d v2 = v1.cross(v3);  // forward
  const Vector3d origin = 0.5 * (ls + rs);

  HandSpherical(s[Joint::kLeftHand] - origin, v1, v2, v3, &f.left_r_mm, &f.left_polar_deg,
                &f.left_azimuth_deg);
  HandSpherical(s[Joint::kRightHand] - origin, v1, v2, v3, &f.right_r_mm, &f.right_polar_deg,
                &f.right_azimuth_deg);

  // Head leaning: neck -> head against the back, in the sagittal plane (v2, v3).
  const Vector3d n = head - neck;
  f.head_lean_deg = std::atan2(n.dot(v2), n.dot(v3)) * kRadToDeg;

  // Back leaning: the back against "up", in the vertical plane of the body's forward direction.
  Vector3d fwd = v2 - v2.dot(up) * up;
  if (fwd.norm() < 1e-9) fwd = v3 - v3.dot(up) * up;  // back horizontal: lie forward/back
  if (fwd.norm() < 1e-9) {
    f.back_lean_deg = 0;
  } else {
    fwd.normalize();
    const Vector3d b = neck - torso;
    f.back_lean_deg = std::atan2(b.dot(fwd), b.dot(up)) * kRadToDeg;
  }

  const double foot = std::min(s[Joint::kLeftFoot].dot(up), s[Joint::kRightFoot].dot(up));
  f.head_height_mm = head.dot(up) - foot;
  f.shoulder_width_mm = (ls - rs).norm();
  f.trunk_mm = back_len;
  if (s.Confidence(Joint::kLeftElbow) >= opt.min_confidence &&
      s.Confidence(Joint::kRightElbow) >= opt.min_confidence)
    f.arm_mm = 0.5 * ((s[Joint::kLeftElbow] - ls).norm() +
                      (s[Joint::kLeftHand] - s[Joint::kLeftElbow]).norm() +
                      (s[Joint::kRightElbow] - rs).norm() +
                      (s[Joint::kRightHand] - s[Joint::kRightElbow]).norm());

  // The legs: thigh direction against "down", and the hips' height in leg lengths.
  f.legs_seen = true;
  for (Joint j : {Joint::kLeftHip, Joint::kLeftKnee, Joint::kLeftFoot, Joint::kRightHip,
                  Joint::kRightKnee, Joint::kRightFoot})
    if (s.Confidence(j) < opt.min_confidence) f.legs_seen = false;
  double thigh_sum = 0, leg_sum = 0;
  for (const auto& [hip, knee, ankle] :
       {std::array{Joint::kLeftHip, Joint::kLeftKnee, Joint::kLeftFoot},
        std::array{Joint::kRightHip, Joint::kRightKnee, Joint::kRightFoot}}) {
    const Vector3d thigh = s[knee] - s[hip];
    const double len = thigh.norm();
    if (len < 1e-6) f.legs_seen = false;
    thigh_sum += len > 0 ? std::acos(std::clamp(-thigh.dot(up) / len, -1.0, 1.0)) * kRadToDeg : 0;
    leg_sum += len + (s[ankle] - s[knee]).norm();
  }
  f.thigh_angle_deg = thigh_sum / 2;
  const double hip_height = 0.5 * (s[Joint::kLeftHip] + s[Joint::kRightHip]).dot(up) - foot;
  f.hip_height_ratio = leg_sum > 1e-6 ? hip_height / (leg_sum / 2) : 0;
  if (leg_sum <= 1e-6) f.legs_seen = false;
  // A finite but absurd coordinate (1e200) can overflow to inf or NaN: such a frame is invalid,
  // and its unusable values are written as 0.
  for (double* v : {&f.left_r_mm, &f.left_polar_deg, &f.left_azimuth_deg, &f.right_r_mm,
                    &f.right_polar_deg, &f.right_azimuth_deg, &f.head_lean_deg, &f.back_lean_deg,
                    &f.head_height_mm, &f.shoulder_width_mm, &f.trunk_mm, &f.arm_mm}) {
    if (!std::isfinite(*v)) {
      f.valid = false;
      *v = 0;
    }
  }
  if (!std::isfinite(f.thigh_angle_deg) || !std::isfinite(f.hip_height_ratio)) {
    f.legs_seen = false;
    f.thigh_angle_deg = f.hip_height_ratio = 0;
  }
  f.posture = ClassifyPosture(f, opt);
  return f;
}

std::vector<SkeletonFeatures> SequenceFeatures(const geometry::SkeletonSequence& seq,
                                               const Vector3d& up,
                                               const SkeletonFeatureOptions& opt) {
  const size_t n = seq.frames.size();
  HSM_CHECK(seq.time_s.size() == n, DataError, "sequence ", seq.id, ": ", n, " frames but ",
            seq.time_s.size(), " timestamps");
  std::vector<SkeletonFeatures> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = FrameFeatures(seq.frames[i], up, opt);
  // The body's size: running median of shoulder width + trunk over the valid frames so far
  // (two heaps: `low` holds the smaller half, its top is the median).
  std::priority_queue<double> low;
  std::priority_queue<double, std::vector<double>, std::greater<>> high;
  double scale = 0;
  for (SkeletonFeatures& f : out) {
    if (f.valid && f.arm_mm > 0) {
      const double v = f.arm_mm;
      if (low.empty() || v <= low.top())
        low.push(v);
      else
        high.push(v);
      if (low.size() > high.size() + 1) {
        high.push(low.top());
        low.pop();
      } else if (high.size() > low.size()) {
        low.push(high.top());
        high.pop();
      }
      scale = low.size() > high.size() ? low.top() : 0.5 * (low.top() + high.top());
    }
    f.body_scale_mm = scale;
  }
  // Speed of the torso over a trailing window, between frames whose torso is confident (a lost
  // torso's guessed position would fake a jump). The first window of a track, which has no
  // past of its full length, uses the span [first frame, first frame + window] instead. A frame
  // exactly one window back is inside: within 1 us, so that the same recording gives the same
  // windows whatever its clock's origin and resolution (at 30 Hz a 0.5 s window ends on a frame,
  // and i / 30 - (i - 15) / 30 is 0.5 only to a rounding, differently for a file's frame times
  // and a bag's nanosecond stamps).
  const double w = opt.speed_window_s + 1e-6;
  std::vector<size_t> idx;
  for (size_t i = 0; i < n; ++i)
    if (seq.frames[i].Confidence(Joint::kTorso) >= opt.min_confidence) idx.push_back(i);
  size_t head_end = 0;  // last position of the first window
  while (!idx.empty() && head_end + 1 < idx.size() &&
         seq.time_s[idx[head_end + 1]] - seq.time_s[idx[0]] <= w)
    ++head_end;
  size_t lo = 0;
  for (size_t m = 0; m < idx.size(); ++m) {
    const double t = seq.time_s[idx[m]];
    while (t - seq.time_s[idx[lo]] > w) ++lo;
    size_t a = lo, b = m;
    if (t - seq.time_s[idx[0]] < w) {
      a = 0;
      b = head_end;
    }
    const double dt = seq.time_s[idx[b]] - seq.time_s[idx[a]];
    out[idx[m]].speed_mm_s =
        dt > 0 ? (seq.frames[idx[b]][Joint::kTorso] - seq.frames[idx[a]][Joint::kTorso]).norm() / dt
               : 0.0;
  }
  return out;
}

}  // namespace hsm::perception
