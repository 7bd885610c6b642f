#include "hsm/perception/skeleton_features.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::perception {
namespace {

using hsm::testing::kPi;

using Eigen::Vector3d;
using geometry::Joint;
using geometry::Skeleton;
using geometry::SkeletonSequence;

// A person standing upright at the origin (feet at y = 0), facing the sensor (-z), y up, in
// the sensor frame's convention: the person's left at smaller x.
Skeleton Upright() {
  Skeleton s;
  s[Joint::kHead] = {0, 1600, 0};
  s[Joint::kNeck] = {0, 1450, 0};
  s[Joint::kTorso] = {0, 1150, 0};
  s[Joint::kLeftShoulder] = {-180, 1450, 0};
  s[Joint::kRightShoulder] = {180, 1450, 0};
  s[Joint::kLeftElbow] = {-200, 1150, 0};
  s[Joint::kRightElbow] = {200, 1150, 0};
  s[Joint::kLeftHand] = {-200, 850, 0};
  s[Joint::kRightHand] = {200, 850, 0};
  s[Joint::kLeftHip] = {-100, 950, 0};
  s[Joint::kRightHip] = {100, 950, 0};
  s[Joint::kLeftKnee] = {-100, 500, 0};
  s[Joint::kRightKnee] = {100, 500, 0};
  s[Joint::kLeftFoot] = {-100, 60, 0};
  s[Joint::kRightFoot] = {100, 60, 0};
  return s;
}

Skeleton Transformed(const Skeleton& s, const Eigen::Matrix3d& r, const Vector3d& t) {
  Skeleton o = s;
  for (auto& p : o.position_mm) p = r * p + t;
  return o;
}

const Vector3d kUp(0, 1, 0);

TEST(SkeletonFeatures, HandAnglesFollowTheBodyFrame) {
  Skeleton s = Upright();
  const Vector3d mid(0, 1450, 0);
  struct Case {
    Vector3d hand;
    double r, polar, azimuth;
  } cases[] = {
      {mid + Vector3d(-500, 0, 0), 500, 0, 0},   // to the person's left
      {mid + Vector3d(0, 0, -400), 400, 90, 0},  // in front (towards the sensor)
      {mid + Vector3d(300, 0, 0), 300, 180, 0},  // to the right
      {mid + Vector3d(0, 0, 250), 250, 270, 0},  // behind
      {mid + Vector3d(0, 600, 0), 600, 0, 90},   // straight up (θp undefined: atan2(0, 0))
      {mid + Vector3d(-300, -300, 0), std::sqrt(2.0) * 300, 0, -45},
      {mid + Vector3d(0, 300, -300), std::sqrt(2.0) * 300, 90, 45},
  };
  SkeletonFeatureOptions opt;
  for (const Case& c : cases) {
    s[Joint::kLeftHand] = c.hand;
    const SkeletonFeatures f = FrameFeatures(s, kUp, opt);
    EXPECT_NEAR(f.left_r_mm, c.r, 1e-9);
    EXPECT_NEAR(f.left_polar_deg, c.polar, 1e-9) << c.hand.transpose();
    EXPECT_NEAR(f.left_azimuth_deg, c.azimuth, 1e-9);
    EXPECT_TRUE(f.valid);
  }
}

TEST(SkeletonFeatures, HandsOnHeadAndNormalSittingMatchFig4_11) {
  // Fig. 4-11 (its LH is the person's right hand): "relaxed, hands on head" has the person's
  // right hand near θp 203°, the left near 336°, both about 61° up; "normal sitting" has the
  // hands in front (θp 25° and 109°) and below the shoulders.
  Skeleton s = Upright();
  const Vector3d mid(0, 1450, 0);
  auto at = [&](double r, double polar_deg, double az_deg) {
    const double p = polar_deg * kPi / 180, a = az_deg * kPi / 180;
    // left = -x, forward = -z, up = +y
    return Vector3d(
        mid + r * Vector3d(-std::cos(a) * std::cos(p), std::sin(a), -std::cos(a) * std::sin(p)));
  };
  s[Joint::kRightHand] = at(235, 203, 61);
  s[Joint::kLeftHand] = at(233, 336, 62);
  SkeletonFeatures f = FrameFeatures(s, kUp, {});
  EXPECT_NEAR(f.right_polar_deg, 203, 1e-9);
  EXPECT_NEAR(f.right_azimuth_deg, 61, 1e-9);
  EXPECT_NEAR(f.right_r_mm, 235, 1e-9);
  EXPECT_NEAR(f.left_polar_deg, 336, 1e-9);
  EXPECT_NEAR(f.left_azimuth_deg, 62, 1e-9);
  // The right hand beside the head, to the right and slightly behind: x > 0, z > 0.
  EXPECT_GT(s[Joint::kRightHand].x(), 0);
  EXPECT_GT(s[Joint::kRightHand].z(), 0);
}

TEST(SkeletonFeatures, HeadAndBackLeaningAreSignedForwardPositive) {
  SkeletonFeatureOptions opt;
  Skeleton s = Upright();
  SkeletonFeatures f = FrameFeatures(s, kUp, opt);
  EXPECT_NEAR(f.head_lean_deg, 0, 1e-9);
  EXPECT_NEAR(f.back_lean_deg, 0, 1e-9);

  // Head 10° forward (towards the sensor, -z) of the back.
  const double a = 10 * kPi / 180;
  s[Joint::kHead] = s[Joint::kNeck] + 150 * Vector3d(0, std::cos(a), -std::sin(a));
  f = FrameFeatures(s, kUp, opt);
  EXPECT_NEAR(f.head_lean_deg, 10, 1e-9);
  EXPECT_NEAR(f.back_lean_deg, 0, 1e-9);

  // The whole upper body leans 25° backwards about the torso (relaxing): back lean -25°, and
  // the head, leaning with the back, keeps head lean 0.
  s = Upright();
  const Vector3d torso = s[Joint::kTorso];
  const Eigen::Matrix3d back = Eigen::AngleAxisd(25 * kPi / 180, Vector3d::UnitX()).matrix();
  for (Joint j : {Joint::kHead, Joint::kNeck, Joint::kLeftShoulder, Joint::kRightShoulder,
                  Joint::kLeftElbow, Joint::kRightElbow, Joint::kLeftHand, Joint::kRightHand})
    s[j] = torso + back * (s[j] - torso);
  ASSERT_GT(s[Joint::kNeck].z(), 0);  // leaning away from the sensor = backwards
  f = FrameFeatures(s, kUp, opt);
  EXPECT_NEAR(f.back_lean_deg, -25, 1e-9);
  EXPECT_NEAR(f.head_lean_deg, 0, 1e-9);
}

TEST(SkeletonFeatures, InvariantToWhereThePersonStandsAndFaces) {
  SkeletonFeatureOptions opt;
  Skeleton s = Upright();
  s[Joint::kLeftHand] = {-150, 1250, -350};
  s[Joint::kRightHand] = {260, 1700, 120};
  s[Joint::kHead] = {0, 1590, -40};
  const SkeletonFeatures a = FrameFeatures(s, kUp, opt);
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(2.1, Vector3d::UnitY()).matrix();
  const SkeletonFeatures b = FrameFeatures(Transformed(s, yaw, {700, -900, 2600}), kUp, opt);
  EXPECT_NEAR(a.left_r_mm, b.left_r_mm, 1e-9);
  EXPECT_NEAR(a.left_polar_deg, b.left_polar_deg, 1e-9);
  EXPECT_NEAR(a.left_azimuth_deg, b.left_azimuth_deg, 1e-9);
  EXPECT_NEAR(a.right_polar_deg, b.right_polar_deg, 1e-9);
  EXPECT_NEAR(a.right_azimuth_deg, b.right_azimuth_deg, 1e-9);
  EXPECT_NEAR(a.head_lean_deg, b.head_lean_deg, 1e-9);
  EXPECT_NEAR(a.back_lean_deg, b.back_lean_deg, 1e-9);
  EXPECT_NEAR(a.head_height_mm, b.head_height_mm, 1e-9);
}

SkeletonSequence Sequence(const std::vector<Skeleton>& frames, double fps) {
  SkeletonSequence q;
  q.id = "test";
  q.frames = frames;
  for (size_t i = 0; i < frames.size(); ++i) {
    q.time_s.push_back(i / fps);
    q.frame_number.push_back(static_cast<long>(i));
  }
  return q;
}

TEST(SkeletonFeatures, TiltedCameraUpFromTheLegs) {
  // A camera pitched 20° down: in its frame the person's vertical is tilted. With the data
  // set's y as "up" the back seems to lean; with "up" from the legs the features are those of
  // the upright person.
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(20 * kPi / 180, Vector3d::UnitX()).matrix();
  std::vector<Skeleton> frames;
  for (int i = 0; i < 10; ++i) {
    Skeleton s = Upright();
    // knees bent a little differently per frame, feet fixed: the mean shank stays vertical
    const double dz = (i % 3 - 1) * 30.0;
    s[Joint::kLeftKnee].z() += dz;
    s[Joint::kRightKnee].z() -= dz;
    frames.push_back(Transformed(s, tilt, {0, 300, 2500}));
  }
  SkeletonSequence seq = Sequence(frames, 30);
  SkeletonFeatureOptions opt;
  UpEstimate hint = EstimateUp(seq, opt);
  EXPECT_FALSE(hint.from_legs);
  EXPECT_EQ(hint.up, kUp);
  opt.up = UpMode::kLegs;
  UpEstimate legs = EstimateUp(seq, opt);
  ASSERT_TRUE(legs.from_legs) << legs.note;
  EXPECT_NEAR(legs.tilt_from_hint_deg, 20, 0.5);
  EXPECT_NEAR(legs.up.dot(tilt * kUp), 1.0, 1e-4);

  const SkeletonFeatures upright = FrameFeatures(Upright(), kUp, opt);
  const SkeletonFeatures with_hint = FrameFeatures(frames[0], hint.up, opt);
  const SkeletonFeatures with_legs = FrameFeatures(frames[0], legs.up, opt);
  EXPECT_NEAR(std::abs(with_hint.back_lean_deg), 20, 1e-6);
  EXPECT_NEAR(with_legs.back_lean_deg, upright.back_lean_deg, 0.5);
  EXPECT_NEAR(with_legs.head_height_mm, upright.head_height_mm, 5);
  // The hand features do not depend on "up".
  EXPECT_NEAR(with_hint.left_polar_deg, upright.left_polar_deg, 1e-6);
  EXPECT_NEAR(with_legs.left_azimuth_deg, upright.left_azimuth_deg, 1e-6);
}

TEST(SkeletonFeatures, UpFromLegsFallsBackWhenImplausibleOrUnknown) {
  SkeletonFeatureOptions opt;
  opt.up = UpMode::kLegs;
  // Lying legs (shank horizontal) point 90° away from the hint: fall back.
  std::vector<Skeleton> frames(5, Upright());
  for (auto& s : frames) {
    s[Joint::kLeftKnee] = s[Joint::kLeftFoot] + Vector3d(0, 0, 400);
    s[Joint::kRightKnee] = s[Joint::kRightFoot] + Vector3d(0, 0, 400);
  }
  UpEstimate e = EstimateUp(Sequence(frames, 30), opt);
  EXPECT_FALSE(e.from_legs);
  EXPECT_EQ(e.up, kUp);
  EXPECT_NE(e.note.find("up_max_tilt_deg"), std::string::npos);
  // Feet not tracked: fall back.
  frames.assign(5, Upright());
  for (auto& s : frames) s.confidence[static_cast<int>(Joint::kLeftFoot)] = 0;
  e = EstimateUp(Sequence(frames, 30), opt);
  EXPECT_FALSE(e.from_legs);
  EXPECT_NE(e.note.find("fewer than 3 frames"), std::string::npos);
}

TEST(SkeletonFeatures, SittingWhenTheHeadIsLow) {
  SkeletonFeatureOptions opt;
  opt.posture_rule = PostureRule::kHeadHeight;  // the thesis' rule
  Skeleton s = Upright();
  SkeletonFeatures f = FrameFeatures(s, kUp, opt);
  EXPECT_NEAR(f.head_height_mm, 1540, 1e-9);
  EXPECT_EQ(f.posture, Posture::kStanding);
  for (auto& p : s.position_mm)
    if (p.y() > 400) p.y() -= 450;  // on a chair: everything above the knees sinks
  f = FrameFeatures(s, kUp, opt);
  EXPECT_NEAR(f.head_height_mm, 1090, 1e-9);
  EXPECT_EQ(f.posture, Posture::kSitting);
  opt.sitting_head_height_mm = 1000;
  EXPECT_EQ(FrameFeatures(s, kUp, opt).posture, Posture::kStanding);
}

// Seated on a chair: hips at seat height, thighs level and pointing forward (-z), shanks
// down to the feet.
Skeleton Seated() {
  Skeleton s = Upright();
  for (auto& p : s.position_mm)
    if (p.y() > 800) p.y() -= 450;  // the upper body sinks onto the seat
  s[Joint::kLeftHip] = {-100, 500, 0};
  s[Joint::kRightHip] = {100, 500, 0};
  s[Joint::kLeftKnee] = {-100, 500, -450};
  s[Joint::kRightKnee] = {100, 500, -450};
  s[Joint::kLeftFoot] = {-100, 60, -450};
  s[Joint::kRightFoot] = {100, 60, -450};
  return s;
}

TEST(SkeletonFeatures, PostureFromTheThighsWhateverTheBodysSize) {
  const SkeletonFeatureOptions opt;  // the default legs rule
  ASSERT_EQ(opt.posture_rule, PostureRule::kLegs);
  const SkeletonFeatures up = FrameFeatures(Upright(), kUp, opt);
  EXPECT_TRUE(up.legs_seen);
  EXPECT_NEAR(up.thigh_angle_deg, 0, 1e-9);
  EXPECT_NEAR(up.hip_height_ratio, (950.0 - 60) / (450 + 440), 1e-9);
  EXPECT_EQ(up.posture, Posture::kStanding);
  const SkeletonFeatures seated = FrameFeatures(Seated(), kUp, opt);
  EXPECT_NEAR(seated.thigh_angle_deg, 90, 1e-9);
  EXPECT_NEAR(seated.hip_height_ratio, 440.0 / (450 + 440), 1e-9);
  EXPECT_EQ(seated.posture, Posture::kSitting);
  // A small person (0.75 of the size): head 1.16 m above the feet, which the thesis' absolute
  // rule calls sitting; the thighs still hang.
  const Skeleton small =
      Transformed(Upright(), 0.75 * Eigen::Matrix3d::Identity(), Vector3d(0, 0, 2000));
  const SkeletonFeatures f = FrameFeatures(small, kUp, opt);
  EXPECT_NEAR(f.head_height_mm, 0.75 * 1540, 1e-9);
  EXPECT_EQ(f.posture, Posture::kStanding);
  SkeletonFeatureOptions thesis = opt;
  thesis.posture_rule = PostureRule::kHeadHeight;
  EXPECT_EQ(FrameFeatures(small, kUp, thesis).posture, Posture::kSitting);
  // Thighs at 60 degrees: sitting at the default 45, standing with a threshold of 70.
  Skeleton perched = Seated();
  for (Joint k : {Joint::kLeftKnee, Joint::kRightKnee})
    perched[k] = perched[k == Joint::kLeftKnee ? Joint::kLeftHip : Joint::kRightHip] +
                 Vector3d(0, -450 * std::cos(kPi / 3), -450 * std::sin(kPi / 3));
  EXPECT_NEAR(FrameFeatures(perched, kUp, opt).thigh_angle_deg, 60, 1e-9);
  EXPECT_EQ(FrameFeatures(perched, kUp, opt).posture, Posture::kSitting);
  SkeletonFeatureOptions wide = opt;
  wide.sitting_thigh_angle_deg = 70;
  EXPECT_EQ(FrameFeatures(perched, kUp, wide).posture, Posture::kStanding);
}

TEST(SkeletonFeatures, UnseenLegsFallBackToTheHeadHeight) {
  const SkeletonFeatureOptions opt;
  Skeleton s = Seated();
  s.confidence[static_cast<int>(Joint::kLeftKnee)] = 0;
  SkeletonFeatures f = FrameFeatures(s, kUp, opt);
  EXPECT_FALSE(f.legs_seen);
  EXPECT_TRUE(f.valid);  // the knees are not among the thesis features' joints
  EXPECT_NEAR(f.head_height_mm, 1090, 1e-9);
  EXPECT_EQ(f.posture, Posture::kSitting);  // 1,090 mm < 1,350 mm
  f.head_height_mm = 1500;
  EXPECT_EQ(ClassifyPosture(f, opt), Posture::kStanding);
  // A thigh of zero length (hip on the knee) is not a seen leg either.
  s = Upright();
  s[Joint::kRightKnee] = s[Joint::kRightHip];
  EXPECT_FALSE(FrameFeatures(s, kUp, opt).legs_seen);
}

TEST(SkeletonFeatures, BodyScaleIsTheRunningMedianArmLength) {
  const SkeletonFeatureOptions opt;
  const double arm = std::hypot(20.0, 300.0) + 300;  // shoulder -> elbow -> hand
  EXPECT_NEAR(FrameFeatures(Upright(), kUp, opt).arm_mm, arm, 1e-9);
  EXPECT_NEAR(FrameFeatures(Upright(), kUp, opt).shoulder_width_mm, 360, 1e-9);
  EXPECT_NEAR(FrameFeatures(Upright(), kUp, opt).trunk_mm, 300, 1e-9);
  // Frames of sizes 1, 1.2, 0.9, 3 (a tracking glitch), 1.1; frame 1 has unconfident elbows.
  const double size[] = {1, 1.2, 0.9, 3, 1.1};
  std::vector<Skeleton> frames;
  for (double k : size)
    frames.push_back(Transformed(Upright(), k * Eigen::Matrix3d::Identity(), Vector3d::Zero()));
  frames[1].confidence[static_cast<int>(Joint::kLeftElbow)] = 0;
  const auto f = SequenceFeatures(Sequence(frames, 30), kUp, opt);
  EXPECT_EQ(f[1].arm_mm, 0);
  EXPECT_NEAR(f[0].body_scale_mm, arm, 1e-9);
  EXPECT_NEAR(f[1].body_scale_mm, arm, 1e-9);         // not measured: unchanged
  EXPECT_NEAR(f[2].body_scale_mm, 0.95 * arm, 1e-9);  // median of 1, 0.9
  EXPECT_NEAR(f[3].body_scale_mm, arm, 1e-9);         // of 1, 0.9, 3: the glitch ignored
  EXPECT_NEAR(f[4].body_scale_mm, 1.05 * arm, 1e-9);  // of 1, 0.9, 3, 1.1
}

TEST(SkeletonFeatures, SpeedOfTheTorsoOverTheWindow) {
  // Walking at 400 mm/s, 30 frames/s, then standing still.
  std::vector<Skeleton> frames;
  for (int i = 0; i < 60; ++i) {
    const double x = i < 40 ? 400.0 * i / 30 : 400.0 * 39 / 30;
    frames.push_back(Transformed(Upright(), Eigen::Matrix3d::Identity(), {x, 0, 2000}));
  }
  SkeletonFeatureOptions opt;
  opt.speed_window_s = 0.5;
  const auto f = SequenceFeatures(Sequence(frames, 30), kUp, opt);
  ASSERT_EQ(f.size(), 60u);
  EXPECT_NEAR(f[0].speed_mm_s, 400, 1e-6);  // no past: the window ahead
  EXPECT_NEAR(f[5].speed_mm_s, 400, 1e-6);
  EXPECT_NEAR(f[30].speed_mm_s, 400, 1e-6);
  EXPECT_NEAR(f[59].speed_mm_s, 0, 1e-9);  // 20 frames still, window 15 frames
  // Half the window still: 7 of 15 frames moving.
  EXPECT_NEAR(f[47].speed_mm_s, 400.0 * 7 / 15, 1e-6);
  // A lost torso (confidence 0, position a guess) does not fake a jump in its neighbours.
  std::vector<Skeleton> still(40, Upright());
  still[20][Joint::kTorso] = {0, 0, 0};
  still[20].confidence[static_cast<int>(Joint::kTorso)] = 0;
  const auto g = SequenceFeatures(Sequence(still, 30), kUp, opt);
  EXPECT_FALSE(g[20].valid);
  EXPECT_EQ(g[25].speed_mm_s, 0);
  EXPECT_EQ(g[35].speed_mm_s, 0);
  // An absurd coordinate makes the frame invalid rather than infinite-and-valid.
  Skeleton huge = Upright();
  huge[Joint::kLeftHand] = {1e200, 1e200, 1e200};
  EXPECT_FALSE(FrameFeatures(huge, kUp, opt).valid);
  // One frame: no motion to measure.
  EXPECT_EQ(SequenceFeatures(Sequence({Upright()}, 30), kUp, opt)[0].speed_mm_s, 0);
}

TEST(SkeletonFeatures, SpeedWindowsDoNotDependOnTheClocksOrigin) {
  // Accelerating, 30 frames/s: the 0.5 s window ends exactly on a frame, and the same times
  // taken from a clock at 1.7e9 s (a ROS bag's stamps) differ from i / 30 by roundings.
  std::vector<Skeleton> frames;
  for (int i = 0; i < 90; ++i)
    frames.push_back(
        Transformed(Upright(), Eigen::Matrix3d::Identity(), {2.0 * i * i, 0, 2000}));
  SkeletonSequence a = Sequence(frames, 30), b = a;
  for (size_t i = 0; i < b.time_s.size(); ++i)
    b.time_s[i] = (1.7e9 + static_cast<double>(i) / 30) - 1.7e9;
  SkeletonFeatureOptions opt;
  opt.speed_window_s = 0.5;
  const auto fa = SequenceFeatures(a, kUp, opt), fb = SequenceFeatures(b, kUp, opt);
  for (size_t i = 0; i < fa.size(); ++i)
    EXPECT_NEAR(fa[i].speed_mm_s, fb[i].speed_mm_s, 1e-4 * fa[i].speed_mm_s) << "frame " << i;
  // A frame exactly one window back is inside it: speed at frame 45 over frames 30..45.
  EXPECT_NEAR(fa[45].speed_mm_s, 2.0 * (45 * 45 - 30 * 30) / 0.5, 1e-6);
}

TEST(SkeletonFeatures, LowConfidenceOrDegenerateFramesAreInvalid) {
  SkeletonFeatureOptions opt;
  Skeleton s = Upright();
  s.confidence[static_cast<int>(Joint::kRightHand)] = 0;
  EXPECT_FALSE(FrameFeatures(s, kUp, opt).valid);
  opt.min_confidence = 0;
  EXPECT_TRUE(FrameFeatures(s, kUp, opt).valid);
  s = Upright();
  s[Joint::kLeftShoulder] = s[Joint::kRightShoulder];  // no shoulder line
  const SkeletonFeatures f = FrameFeatures(s, kUp, opt);
  EXPECT_FALSE(f.valid);
  EXPECT_TRUE(std::isfinite(f.left_polar_deg));
  EXPECT_TRUE(std::isfinite(f.back_lean_deg));
}

TEST(SkeletonFeatures, QuantisedOneHotBins) {
  SkeletonFeatures f;
  f.left_r_mm = 250;          // near
  f.left_polar_deg = 200;     // bin 2
  f.left_azimuth_deg = 61;    // (61 + 90) / 22.5 = 6.7 -> bin 6
  f.right_r_mm = 650;         // far
  f.right_polar_deg = 359.9;  // bin 3
  f.right_azimuth_deg = 90;   // top edge -> last bin
  f.head_lean_deg = 4;
  f.back_lean_deg = -2;
  f.speed_mm_s = 9;
  std::vector<double> v(FeatureDim(FeatureSet::kQuantised));
  ASSERT_EQ(v.size(), 31u);
  ASSERT_EQ(FeatureNames(FeatureSet::kQuantised).size(), 31u);
  FeatureVector(f, FeatureSet::kQuantised, 400, v);
  std::vector<double> want(31, 0.0);
  want[0] = 1;           // left near
  want[2 + 2] = 1;       // left polar bin 2
  want[6 + 6] = 1;       // left azimuth bin 6
  want[14 + 1] = 1;      // right far
  want[14 + 2 + 3] = 1;  // right polar bin 3
  want[14 + 6 + 7] = 1;  // right azimuth bin 7
  want[28] = 4;
  want[29] = -2;
  want[30] = 9;
  EXPECT_EQ(v, want);
  std::vector<double> t(FeatureDim(FeatureSet::kThesis));
  FeatureVector(f, FeatureSet::kThesis, 400, t);
  EXPECT_EQ(t, (std::vector<double>{250, 200, 61, 650, 359.9, 90, 4, -2, 9}));
  EXPECT_EQ(FeatureNames(FeatureSet::kThesis)[8], "speed_mm_s");
}

TEST(SkeletonFeatures, CartesianHandsAreBodyFrameCoordinates) {
  // Left hand 300 mm to the person's left and 100 mm up, right hand 400 mm in front.
  Skeleton s = Upright();
  const Vector3d mid(0, 1450, 0);
  s[Joint::kLeftHand] = mid + Vector3d(-300, 100, 0);
  s[Joint::kRightHand] = mid + Vector3d(0, 0, -400);
  const SkeletonFeatures f = FrameFeatures(s, kUp, {});
  std::vector<double> v(FeatureDim(FeatureSet::kCartesian));
  ASSERT_EQ(v.size(), 9u);
  FeatureVector(f, FeatureSet::kCartesian, 400, v);
  EXPECT_NEAR(v[0], 300, 1e-9);  // left
  EXPECT_NEAR(v[1], 0, 1e-9);    // forward
  EXPECT_NEAR(v[2], 100, 1e-9);  // up
  EXPECT_NEAR(v[3], 0, 1e-9);
  EXPECT_NEAR(v[4], 400, 1e-9);
  EXPECT_NEAR(v[5], 0, 1e-9);
  // No jump where θp wraps: hands just behind and just in front of the left side.
  SkeletonFeatures a = f, b = f;
  a.left_polar_deg = 359.5;
  b.left_polar_deg = 0.5;
  std::vector<double> va(9), vb(9);
  FeatureVector(a, FeatureSet::kCartesian, 400, va);
  FeatureVector(b, FeatureSet::kCartesian, 400, vb);
  EXPECT_NEAR(va[0], vb[0], 1e-9);
  EXPECT_NEAR(va[1], -vb[1], 1e-9);
  EXPECT_LT(std::abs(va[1] - vb[1]), 6);  // mm, where θp itself jumps by 359°
  EXPECT_EQ(FeatureNames(FeatureSet::kCartesian)[2], "left_z_mm");
  EXPECT_EQ(ParseFeatureSet("cartesian"), FeatureSet::kCartesian);
  EXPECT_EQ(FeatureSetName(FeatureSet::kCartesian), "cartesian");
}

TEST(SkeletonFeatures, OptionsFromConfigAreStrict) {
  SkeletonFeatureOptions o = ReadSkeletonFeatureOptions(
      Config::Parse("up: legs\nsitting_head_height_mm: 1300\nspeed_window_s: 1\n", "t.yaml"));
  EXPECT_EQ(o.up, UpMode::kLegs);
  EXPECT_EQ(o.sitting_head_height_mm, 1300);
  EXPECT_EQ(o.speed_window_s, 1);
  EXPECT_TRUE(hsm::testing::ThrowsWith<ConfigError>(
      [] { ReadSkeletonFeatureOptions(Config::Parse("up: down\n", "t.yaml")); },
      {"t.yaml", "up", "hint or legs"}));
  EXPECT_TRUE(hsm::testing::ThrowsWith<ConfigError>(
      [] { ReadSkeletonFeatureOptions(Config::Parse("speed_window_s: 0\n", "t.yaml")); },
      {"speed_window_s", "> 0"}));
  EXPECT_EQ(o.posture_rule, PostureRule::kLegs);
  o = ReadSkeletonFeatureOptions(
      Config::Parse("posture_rule: head_height\nsitting_thigh_angle_deg: 50\n", "t.yaml"));
  EXPECT_EQ(o.posture_rule, PostureRule::kHeadHeight);
  EXPECT_EQ(o.sitting_thigh_angle_deg, 50);
  EXPECT_EQ(o.ToJson().at("posture_rule"), "head_height");
  EXPECT_TRUE(hsm::testing::ThrowsWith<ConfigError>(
      [] { ReadSkeletonFeatureOptions(Config::Parse("posture_rule: knees\n", "t.yaml")); },
      {"t.yaml", "posture_rule", "legs or head_height"}));
  EXPECT_TRUE(hsm::testing::ThrowsWith<ConfigError>(
      [] { ReadSkeletonFeatureOptions(Config::Parse("sitting_thigh_angle_deg: 180\n", "t.yaml")); },
      {"sitting_thigh_angle_deg", "(0, 180)"}));
  EXPECT_TRUE(hsm::testing::ThrowsWith<UsageError>(
      [] { ParseFeatureSet("hog"); }, {"hog", "thesis, quantised, cartesian, windowed or body"}));
  EXPECT_EQ(ParseFeatureSet("body"), FeatureSet::kBody);
  EXPECT_FALSE(IsPerFrame(FeatureSet::kBody));
  EXPECT_EQ(FeatureNames(FeatureSet::kBody).size(),
            static_cast<size_t>(FeatureDim(FeatureSet::kBody)));
  EXPECT_EQ(FeatureNames(FeatureSet::kBody)[9], "left_x_min_arm");
}

}  // namespace
}  // namespace hsm::perception
