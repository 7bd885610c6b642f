#pragma once
// A Kinect-like RGB-D renderer for people moving as real skeleton tracks (`hsm render`):
// bodies of capsules around the 15 joints, a simple office scene of boxes on a floor, a pinhole
// camera, and the depth sensor's faults (range limits, disparity noise and quantisation, invalid
// pixels at depth edges). Each frame gives depth, intensity, a person mask and the ground-truth
// skeleton in the camera frame and in pixels.
//
// Colour: people have a skin-coloured face, neck and hands (and forearms with short sleeves),
// hair on the back and top of the head, and coloured clothes; furniture has its own colour; the
// colour image is the same Lambertian shading of these reflectances under white light.
//
// Frames: world x, y on the floor, z up, metres. Camera (OpenCV): x right, y down, z forward;
// depth is the camera-frame z. Deterministic: the noise of a frame depends only on (seed, frame).
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/geometry/skeleton.h"
#include "hsm/io/mesh.h"
#include "hsm/io/rgbd_sequence.h"

namespace hsm::sim {

// Capsule radii of the body, metres (> 0).
struct BodyShape {
  double head = 0.10;        // sphere at the head joint
  double neck = 0.05;        // head - neck
  double torso = 0.14;       // neck - torso and torso - hip centre
  double hips = 0.10;        // left hip - right hip
  double upper_arm = 0.045;  // shoulder - elbow (and neck - shoulder)
  double forearm = 0.04;     // elbow - hand
  double hand = 0.045;       // sphere at each hand
  double thigh = 0.07;       // hip - knee
  double shin = 0.05;        // knee - foot
  double foot = 0.05;        // sphere at each foot
  void Check() const;        // ConfigError naming render.body.<key>
};

// What a capsule is made of (its colour in the colour image).
enum class Part { kHead, kSkin, kShirt, kSleeve, kTrousers, kShoes };

struct Capsule {
  Eigen::Vector3d a, b;  // segment ends, world metres (a == b: a sphere)
  double radius = 0;
  Part part = Part::kShirt;
};

// Linear RGB reflectances in [0, 1].
using Rgb = Eigen::Vector3d;

// A person's colours. The head sphere is skin on the face (the front of the head below the
// hairline, the person facing (left hip - right hip) x up) and hair elsewhere.
struct Appearance {
  Rgb skin{0.84, 0.74, 0.59}, hair{0.23, 0.16, 0.11};
  Rgb shirt{0.20, 0.28, 0.45}, trousers{0.18, 0.18, 0.20}, shoes{0.08, 0.07, 0.07};
  bool short_sleeves = false;  // forearms skin, else shirt
};
// The Monk Skin Tone scale's ten swatches, light (0) to dark (9), as reflectances.
Rgb SkinTone(int index);  // index in [0, 9]
// A person's colours drawn from `seed` (deterministic): a skin tone of the Monk scale, a hair
// colour, shirt and trousers from office clothes, sleeves short one time in four.
Appearance AppearanceFromSeed(uint64_t seed);

// The skeleton's joints in world metres (index = geometry::Joint).
using JointsWorld = std::array<Eigen::Vector3d, geometry::kJointCount>;

// Places a sensor-frame skeleton (millimetres, `up` the data set's up axis in the sensor frame)
// in the world: rotated so `up` is world z, the hip centre over `floor_xy`, the lowest foot on
// the floor, facing `heading_rad` (the direction from the hips' midpoint, right to left hip,
// rotated by +90 degrees, points along heading). `anchor` (optional) fixes the translation and
// rotation from a reference frame, so a sequence moves as recorded instead of being re-centred
// at every frame.
struct Placement {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // world_from_sensor
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // metres
};
Placement PlaceOnFloor(const geometry::Skeleton& reference, const Eigen::Vector3d& up,
                       const Eigen::Vector2d& floor_xy, double heading_rad);
JointsWorld ToWorld(const geometry::Skeleton& s, const Placement& p);
// A synthetic person standing at floor point (x, y) facing +x (towards a camera on +x; the left
// side +y), the head joint at `height` m, arms down; with reach > 0 the left arm is held out
// backwards (towards -x) by that many metres. For tests and benchmarks of the detector.
JointsWorld StandingPose(double x, double y, double height = 1.65, double reach = 0);
// The joints turned by yaw_rad about the vertical axis through the hips' midpoint.
JointsWorld Turned(const JointsWorld& joints, double yaw_rad);

std::vector<Capsule> BodyCapsules(const JointsWorld& joints, const BodyShape& shape);

struct Box {
  std::string name;
  Eigen::Vector3d lo, hi;  // axis-aligned corners, world metres, lo < hi
  double albedo = 0.5;     // intensity factor in (0, 1]
  Rgb rgb{-1, -1, -1};     // colour reflectances; negative: grey of the albedo
};
// A triangle mesh in the world (io/mesh.h placed by PlaceMesh), drawn by rasterisation (a depth
// buffer, perspective-correct colour) rather than ray casting; objects_mask names it.
struct SceneMesh {
  std::string name;
  std::vector<Eigen::Vector3f> vertices;  // world metres
  std::vector<Eigen::Vector3f> colours;   // per vertex, RGB reflectances in [0, 1]
  std::vector<std::array<int, 3>> triangles;
};
// A mesh's vertices scaled about its base centre (the middle of its bounding box's footprint,
// at its lowest z), that point then put at `base` (world metres) and the mesh turned by yaw_rad
// about the vertical through it: an object standing on a surface.
SceneMesh PlaceMesh(const io::Mesh& m, const Eigen::Vector3d& base, double yaw_rad, double scale,
                    std::string name);

struct OfficeScene {
  bool floor = true;  // the plane z = 0
  double floor_albedo = 0.45;
  std::vector<Box> boxes;
  std::vector<SceneMesh> meshes;
};
// Walls 4 m from the origin on three sides, a desk, a chair and a sofa near the person's place
// at the origin, leaving a circle of radius 1.2 m free for the camera's orbit at 1.5 m.
OfficeScene DefaultOfficeScene();

struct DepthSensor {
  bool noise = true;                 // false: exact depth (still range-limited and edge-cut)
  double min_range_m = 0.5;          // nearer surfaces give no depth
  double max_range_m = 5.0;          // farther surfaces give no depth
  double baseline_m = 0.075;         // projector-camera baseline of the disparity model
  double disparity_sigma_px = 0.05;  // Gaussian noise on disparity f * b / z, pixels
  double disparity_step_px = 0.125;  // disparity quantisation (1/8 pixel)
  // A pixel whose 4-neighbour is nearer or farther by more than this fraction of its depth (or
  // has no surface) gives no depth: the Kinect's dropouts at depth discontinuities.
  double edge_jump_ratio = 0.05;
  double person_albedo = 0.7;
  void Check() const;  // ConfigError naming render.sensor.<key>
};

struct RenderedFrame {
  cv::Mat depth_m;       // CV_32FC1 metres, 0 = no depth
  cv::Mat intensity;     // CV_8UC1 (Lambertian shading of the albedo, light at the camera)
  cv::Mat bgr;           // CV_8UC3 colour (the same shading of the colours), OpenCV's BGR order
  cv::Mat mask;          // CV_8UC1: 0 background, 1 + index of the person visible at the pixel
  cv::Mat objects_mask;  // CV_8UC1: 0 none, 1 + index of the scene's mesh visible at the pixel
  std::vector<int> person_pixels;  // per person: mask pixels
  // Per person, per joint: camera-frame metres and pixel coordinates (may be outside the image).
  std::vector<std::array<Eigen::Vector3d, geometry::kJointCount>> joints_camera_m;
  std::vector<std::array<Eigen::Vector2d, geometry::kJointCount>> joints_px;
};

// A camera at `eye` looking at `target` (world metres), world z up.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

// Renders people (their joints in world metres) in the scene from world_from_camera; person p
// looks as looks[p] (people beyond looks.size(): the default Appearance).
RenderedFrame RenderFrame(const io::CameraConfig& camera,
                          const Eigen::Isometry3d& world_from_camera,
                          const std::vector<JointsWorld>& people, const BodyShape& shape,
                          const OfficeScene& scene, const DepthSensor& sensor, uint64_t seed,
                          uint64_t frame, const std::vector<Appearance>& looks = {});

// The `render:` section: body: {BodyShape keys}, sensor: {DepthSensor keys}. Finish() on the
// caller.
void ReadRenderOptions(const Config& c, BodyShape* body, DepthSensor* sensor);

}  // namespace hsm::sim
