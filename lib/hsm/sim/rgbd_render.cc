#include "hsm/sim/rgbd_render.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"

namespace hsm::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kAnkleHeightM = 0.06;  // the lowest foot joint above the floor

using geometry::Joint;

int J(Joint j) { return static_cast<int>(j); }

// Ray (origin o, unit direction d) against a capsule; the distance along the ray or kInf.
// Sides: the infinite cylinder clipped to the segment; caps: spheres at the ends.
double HitCapsule(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Capsule& c) {
  const Eigen::Vector3d ba = c.b - c.a, oa = o - c.a;
  const double r2 = c.radius * c.radius;
  const double baba = ba.dot(ba);
  if (baba > 1e-18) {
    const double bard = ba.dot(d), baoa = ba.dot(oa), rdoa = d.dot(oa), oaoa = oa.dot(oa);
    const double qa = baba - bard * bard, qb = baba * rdoa - baoa * bard,
                 qc = baba * oaoa - baoa * baoa - r2 * baba;
    const double h = qb * qb - qa * qc;
    if (h >= 0 && qa > 1e-18) {
      const double t = (-qb - std::sqrt(h)) / qa;
      const double y = baoa + t * bard;
      if (y > 0 && y < baba && t > 0) return t;
    }
  }
  // The nearer end sphere.
  double best = kInf;
  for (const Eigen::Vector3d* end : {&c.a, &c.b}) {
    const Eigen::Vector3d oc = o - *end;
    const double b = d.dot(oc), cc = oc.dot(oc) - r2;
    const double h = b * b - cc;
    if (h < 0) continue;
    const double t = -b - std::sqrt(h);
    if (t > 0) best = std::min(best, t);
  }
  return best;
}

Eigen::Vector3d CapsuleNormal(const Eigen::Vector3d& p, const Capsule& c) {
  const Eigen::Vector3d ba = c.b - c.a;
  const double baba = ba.dot(ba);
  const double s = baba > 1e-18 ? std::clamp((p - c.a).dot(ba) / baba, 0.0, 1.0) : 0.0;
  const Eigen::Vector3d n = p - (c.a + s * ba);
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d(0, 0, 1);
}

// Slab test; the entry distance (> 0) and the entry face's normal.
double HitBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& b,
              Eigen::Vector3d* normal) {
  double t0 = -kInf, t1 = kInf;
  int axis = -1;
  double sign = 1;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (o[k] < b.lo[k] || o[k] > b.hi[k]) return kInf;
      continue;
    }
    double ta = (b.lo[k] - o[k]) / d[k], tb = (b.hi[k] - o[k]) / d[k];
    double s = -1;  // entering through lo: the outward normal is -axis
    if (ta > tb) {
      std::swap(ta, tb);
      s = 1;
    }
    if (ta > t0) {
      t0 = ta;
      axis = k;
      sign = s;
    }
    t1 = std::min(t1, tb);
  }
  if (t0 > t1 || t0 <= 0 || axis < 0) return kInf;  // missed, or the camera is inside
  *normal = Eigen::Vector3d::Zero();
  (*normal)[axis] = sign;
  return t0;
}

// A standard normal from the hash stream (Box-Muller on two uniforms).
double Gauss(uint64_t seed, uint64_t i) {
  const double u1 = std::max(HashUniform01(seed, 2 * i), 1e-300);
  const double u2 = HashUniform01(seed, 2 * i + 1);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

uint64_t MixSeed(uint64_t a, uint64_t b) {
  uint64_t z = a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

void BodyShape::Check() const {
  for (const auto& [name, v] :
       std::initializer_list<std::pair<const char*, double>>{{"head", head},
                                                             {"neck", neck},
                                                             {"torso", torso},
                                                             {"hips", hips},
                                                             {"upper_arm", upper_arm},
                                                             {"forearm", forearm},
                                                             {"hand", hand},
                                                             {"thigh", thigh},
                                                             {"shin", shin},
                                                             {"foot", foot}})
    HSM_CHECK(std::isfinite(v) && v > 0 && v < 1, ConfigError, "render.body.", name,
              " must be a radius in (0, 1) m, got ", v);
}

void DepthSensor::Check() const {
  HSM_CHECK(std::isfinite(min_range_m) && min_range_m >= 0, ConfigError,
            "render.sensor.min_range_m must be >= 0, got ", min_range_m);
  HSM_CHECK(std::isfinite(max_range_m) && max_range_m > min_range_m, ConfigError,
            "render.sensor.max_range_m must be > min_range_m, got ", max_range_m);
  HSM_CHECK(std::isfinite(baseline_m) && baseline_m > 0, ConfigError,
            "render.sensor.baseline_m must be > 0, got ", baseline_m);
  HSM_CHECK(std::isfinite(disparity_sigma_px) && disparity_sigma_px >= 0, ConfigError,
            "render.sensor.disparity_sigma_px must be >= 0, got ", disparity_sigma_px);
  HSM_CHECK(std::isfinite(disparity_step_px) && disparity_step_px >= 0, ConfigError,
            "render.sensor.disparity_step_px must be >= 0 (0: no quantisation), got ",
            disparity_step_px);
  HSM_CHECK(std::isfinite(edge_jump_ratio) && edge_jump_ratio > 0, ConfigError,
            "render.sensor.edge_jump_ratio must be > 0, got ", edge_jump_ratio);
  HSM_CHECK(std::isfinite(person_albedo) && person_albedo > 0 && person_albedo <= 1, ConfigError,
            "render.sensor.person_albedo must be in (0, 1], got ", person_albedo);
}

void ReadRenderOptions(const Config& c, BodyShape* body, DepthSensor* sensor) {
  const Config b = c.Child("body");
  b.Get("head", &body->head);
  b.Get("neck", &body->neck);
  b.Get("torso", &body->torso);
  b.Get("hips", &body->hips);
  b.Get("upper_arm", &body->upper_arm);
  b.Get("forearm", &body->forearm);
  b.Get("hand", &body->hand);
  b.Get("thigh", &body->thigh);
  b.Get("shin", &body->shin);
  b.Get("foot", &body->foot);
  const Config s = c.Child("sensor");
  s.Get("noise", &sensor->noise);
  s.Get("min_range_m", &sensor->min_range_m);
  s.Get("max_range_m", &sensor->max_range_m);
  s.Get("baseline_m", &sensor->baseline_m);
  s.Get("disparity_sigma_px", &sensor->disparity_sigma_px);
  s.Get("disparity_step_px", &sensor->disparity_step_px);
  s.Get("edge_jump_ratio", &sensor->edge_jump_ratio);
  s.Get("person_albedo", &sensor->person_albedo);
  body->Check();
  sensor->Check();
}

Placement PlaceOnFloor(const geometry::Skeleton& ref, const Eigen::Vector3d& up,
                       const Eigen::Vector2d& floor_xy, double heading_rad) {
  HSM_CHECK(up.norm() > 0, DataError, "PlaceOnFloor: the up axis is zero");
  Placement p;
  const Eigen::Matrix3d r1 =
      Eigen::Quaterniond::FromTwoVectors(up.normalized(), Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  auto m = [&](Joint j) {
    Eigen::Vector3d v = r1 * (ref[j] / 1000.0);
    return v;
  };
  // Facing = (left hip - right hip) x up: a person's left is on their left hand side.
  Eigen::Vector3d left = m(Joint::kLeftHip) - m(Joint::kRightHip);
  left.z() = 0;
  double yaw = 0;
  if (left.norm() > 1e-9) {
    const Eigen::Vector3d facing = left.cross(Eigen::Vector3d::UnitZ());
    yaw = heading_rad - std::atan2(facing.y(), facing.x());
  }
  p.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * r1;
  Eigen::Vector3d hip = 0.5 * (ref[Joint::kLeftHip] + ref[Joint::kRightHip]) / 1000.0;
  hip = p.rotation * hip;
  const double foot = std::min((p.rotation * (ref[Joint::kLeftFoot] / 1000.0)).z(),
                               (p.rotation * (ref[Joint::kRightFoot] / 1000.0)).z());
  p.translation =
      Eigen::Vector3d(floor_xy.x() - hip.x(), floor_xy.y() - hip.y(), kAnkleHeightM - foot);
  return p;
}

JointsWorld ToWorld(const geometry::Skeleton& s, const Placement& p) {
  JointsWorld out;
  for (int j = 0; j < geometry::kJointCount; ++j)
    out[j] = p.rotation * (s.position_mm[j] / 1000.0) + p.translation;
  return out;
}

std::vector<Capsule> BodyCapsules(const JointsWorld& q, const BodyShape& s) {
  auto at = [&](Joint j) { return q[J(j)]; };
  const Eigen::Vector3d hip_centre = 0.5 * (at(Joint::kLeftHip) + at(Joint::kRightHip));
  using P = Part;
  std::vector<Capsule> c = {
      {at(Joint::kHead), at(Joint::kHead), s.head, P::kHead},
      {at(Joint::kHead), at(Joint::kNeck), s.neck, P::kSkin},
      {at(Joint::kNeck), at(Joint::kTorso), s.torso, P::kShirt},
      {at(Joint::kTorso), hip_centre, s.torso, P::kShirt},
      {at(Joint::kLeftHip), at(Joint::kRightHip), s.hips, P::kTrousers},
      {at(Joint::kNeck), at(Joint::kLeftShoulder), s.upper_arm, P::kShirt},
      {at(Joint::kNeck), at(Joint::kRightShoulder), s.upper_arm, P::kShirt},
      {at(Joint::kLeftShoulder), at(Joint::kLeftElbow), s.upper_arm, P::kShirt},
      {at(Joint::kRightShoulder), at(Joint::kRightElbow), s.upper_arm, P::kShirt},
      {at(Joint::kLeftElbow), at(Joint::kLeftHand), s.forearm, P::kSleeve},
      {at(Joint::kRightElbow), at(Joint::kRightHand), s.forearm, P::kSleeve},
      {at(Joint::kLeftHand), at(Joint::kLeftHand), s.hand, P::kSkin},
      {at(Joint::kRightHand), at(Joint::kRightHand), s.hand, P::kSkin},
      {at(Joint::kLeftHip), at(Joint::kLeftKnee), s.thigh, P::kTrousers},
      {at(Joint::kRightHip), at(Joint::kRightKnee), s.thigh, P::kTrousers},
      {at(Joint::kLeftKnee), at(Joint::kLeftFoot), s.shin, P::kTrousers},
      {at(Joint::kRightKnee), at(Joint::kRightFoot), s.shin, P::kTrousers},
      {at(Joint::kLeftFoot), at(Joint::kLeftFoot), s.foot, P::kShoes},
      {at(Joint::kRightFoot), at(Joint::kRightFoot), s.foot, P::kShoes},
  };
  return c;
}

OfficeScene DefaultOfficeScene() {
  // Off-white walls, a wooden desk (wood is skin-coloured to a colour rule), a blue-grey chair
  // and a green sofa.
  const Rgb kWall{0.85, 0.83, 0.78}, kWood{0.55, 0.38, 0.22}, kFabric{0.25, 0.28, 0.35},
      kSofa{0.30, 0.42, 0.32};
  OfficeScene s;
  const double wall = 4.0, h = 2.6;
  s.boxes = {
      {"wall_north", {-wall, wall, 0}, {wall, wall + 0.1, h}, 0.8, kWall},
      {"wall_west", {-wall - 0.1, -wall, 0}, {-wall, wall, h}, 0.75, kWall},
      {"wall_east", {wall, -wall, 0}, {wall + 0.1, wall, h}, 0.75, kWall},
      {"desk", {-0.7, 2.0, 0}, {0.7, 2.7, 0.74}, 0.55, kWood},
      {"chair", {2.2, -0.3, 0}, {2.7, 0.2, 0.46}, 0.35, kFabric},
      {"chair_back", {2.62, -0.3, 0.46}, {2.7, 0.2, 0.95}, 0.35, kFabric},
      {"sofa", {-3.0, -1.2, 0}, {-2.1, 1.2, 0.45}, 0.6, kSofa},
      {"sofa_back", {-3.0, -1.2, 0.45}, {-2.75, 1.2, 0.85}, 0.6, kSofa},
  };
  return s;
}

JointsWorld StandingPose(double x, double y, double height, double reach) {
  using geometry::Joint;
  const double s = height / 1.65;
  auto p = [&](double dx, double dy, double z) { return Eigen::Vector3d(x + dx, y + dy, z * s); };
  JointsWorld q;
  auto set = [&](Joint j, const Eigen::Vector3d& v) { q[static_cast<int>(j)] = v; };
  set(Joint::kHead, p(0, 0, 1.65));
  set(Joint::kNeck, p(0, 0, 1.45));
  set(Joint::kTorso, p(0, 0, 1.15));
  set(Joint::kLeftShoulder, p(0, 0.2, 1.42));
  set(Joint::kRightShoulder, p(0, -0.2, 1.42));
  set(Joint::kLeftElbow, reach > 0 ? p(-reach / 2, 0.22, 1.40) : p(0, 0.24, 1.15));
  set(Joint::kRightElbow, p(0, -0.24, 1.15));
  set(Joint::kLeftHand, reach > 0 ? p(-reach, 0.24, 1.38) : p(0.05, 0.25, 0.9));
  set(Joint::kRightHand, p(0.05, -0.25, 0.9));
  set(Joint::kLeftHip, p(0, 0.1, 0.92));
  set(Joint::kRightHip, p(0, -0.1, 0.92));
  set(Joint::kLeftKnee, p(0, 0.1, 0.5));
  set(Joint::kRightKnee, p(0, -0.1, 0.5));
  set(Joint::kLeftFoot, p(0, 0.1, 0.08));
  set(Joint::kRightFoot, p(0, -0.1, 0.08));
  return q;
}

JointsWorld Turned(const JointsWorld& q, double yaw) {
  const Eigen::Vector3d c =
      0.5 * (q[J(Joint::kLeftHip)] + q[J(Joint::kRightHip)]).cwiseProduct(Eigen::Vector3d(1, 1, 0));
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  JointsWorld out;
  for (int j = 0; j < geometry::kJointCount; ++j) out[j] = r * (q[j] - c) + c;
  return out;
}

Rgb SkinTone(int index) {
  // Monk Skin Tone scale (Monk, 2019), swatches #f6ede4 ... #292420.
  static constexpr std::array<std::array<int, 3>, 10> kMonk = {{{246, 237, 228},
                                                                {243, 231, 219},
                                                                {247, 234, 208},
                                                                {234, 218, 186},
                                                                {215, 189, 150},
                                                                {160, 126, 86},
                                                                {130, 92, 67},
                                                                {96, 65, 52},
                                                                {58, 49, 42},
                                                                {41, 36, 32}}};
  HSM_CHECK(index >= 0 && index < 10, DataError, "SkinTone: index ", index, " not in [0, 9]");
  const auto& c = kMonk[index];
  return Rgb(c[0], c[1], c[2]) / 255.0;
}

Appearance AppearanceFromSeed(uint64_t seed) {
  static const Rgb kHair[] = {{0.06, 0.05, 0.05},
                              {0.23, 0.16, 0.11},
                              {0.45, 0.32, 0.18},
                              {0.78, 0.66, 0.42},
                              {0.62, 0.62, 0.60}};
  static const Rgb kShirt[] = {{0.20, 0.28, 0.45}, {0.88, 0.88, 0.86}, {0.62, 0.14, 0.14},
                               {0.25, 0.45, 0.30}, {0.45, 0.45, 0.47}, {0.10, 0.10, 0.12},
                               {0.55, 0.70, 0.85}};
  static const Rgb kTrousers[] = {
      {0.18, 0.18, 0.20}, {0.12, 0.16, 0.30}, {0.50, 0.44, 0.34}, {0.30, 0.30, 0.32}};
  auto pick = [&](uint64_t k, size_t n) {
    return static_cast<size_t>(std::min<double>(n - 1, HashUniform01(seed, k) * n));
  };
  Appearance a;
  a.skin = SkinTone(static_cast<int>(pick(0, 10)));
  a.hair = kHair[pick(1, std::size(kHair))];
  a.shirt = kShirt[pick(2, std::size(kShirt))];
  a.trousers = kTrousers[pick(3, std::size(kTrousers))];
  a.short_sleeves = HashUniform01(seed, 4) < 0.25;
  return a;
}

Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  HSM_CHECK(x.norm() > 1e-9, DataError, "LookAt: the camera looks straight up or down");
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = y;
  t.linear().col(2) = z;
  t.translation() = eye;
  return t;
}

SceneMesh PlaceMesh(const io::Mesh& m, const Eigen::Vector3d& base, double yaw_rad, double scale,
                    std::string name) {
  HSM_CHECK(scale > 0 && std::isfinite(scale), ConfigError, "mesh scale must be > 0");
  const Eigen::Vector3f lo = m.Min(), hi = m.Max();
  const Eigen::Vector3f foot(0.5f * (lo.x() + hi.x()), 0.5f * (lo.y() + hi.y()), lo.z());
  const Eigen::Matrix3f rot =
      Eigen::AngleAxisf(static_cast<float>(yaw_rad), Eigen::Vector3f::UnitZ()).toRotationMatrix();
  SceneMesh out;
  out.name = std::move(name);
  out.vertices.reserve(m.vertices.size());
  for (const Eigen::Vector3f& v : m.vertices) {
    out.vertices.push_back(rot * ((v - foot) * static_cast<float>(scale)) + base.cast<float>());
  }
  out.colours = m.colours;
  out.triangles = m.triangles;
  return out;
}

namespace {

// The meshes drawn into per-pixel buffers: camera-frame z (0 = none), colour, world normal and
// the mesh's index, nearest first.
struct MeshBuffers {
  cv::Mat z;  // CV_32FC1
  std::vector<Eigen::Vector3f> colour, normal;
  std::vector<int> id;
};

MeshBuffers RasteriseMeshes(const std::vector<SceneMesh>& meshes, const io::CameraConfig& cam,
                            const Eigen::Isometry3d& camera_from_world) {
  const int w = cam.width, h = cam.height;
  MeshBuffers b;
  b.z = cv::Mat(h, w, CV_32FC1, cv::Scalar(0));
  const size_t n = static_cast<size_t>(w) * h;
  b.colour.assign(n, Eigen::Vector3f::Zero());
  b.normal.assign(n, Eigen::Vector3f::UnitZ());
  b.id.assign(n, -1);
  const Eigen::Matrix3f rot = camera_from_world.linear().cast<float>();
  const Eigen::Vector3f trans = camera_from_world.translation().cast<float>();
  for (size_t k = 0; k < meshes.size(); ++k) {
    const SceneMesh& m = meshes[k];
    std::vector<Eigen::Vector3f> pc(m.vertices.size());
    for (size_t i = 0; i < pc.size(); ++i) pc[i] = rot * m.vertices[i] + trans;
    for (const auto& t : m.triangles) {
      const Eigen::Vector3f &a = pc[t[0]], &bb = pc[t[1]], &c = pc[t[2]];
      if (a.z() < 0.05f || bb.z() < 0.05f || c.z() < 0.05f) continue;  // at or behind the camera
      const auto project = [&](const Eigen::Vector3f& p) {
        return Eigen::Vector2f(
            static_cast<float>(cam.fx) * p.x() / p.z() + static_cast<float>(cam.cx),
            static_cast<float>(cam.fy) * p.y() / p.z() + static_cast<float>(cam.cy));
      };
      const Eigen::Vector2f p0 = project(a), p1 = project(bb), p2 = project(c);
      const float area = (p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x();
      if (std::abs(area) < 1e-9f) continue;
      const int u0 = std::max(0, static_cast<int>(std::floor(std::min({p0.x(), p1.x(), p2.x()}))));
      const int u1 =
          std::min(w - 1, static_cast<int>(std::ceil(std::max({p0.x(), p1.x(), p2.x()}))));
      const int v0 = std::max(0, static_cast<int>(std::floor(std::min({p0.y(), p1.y(), p2.y()}))));
      const int v1 =
          std::min(h - 1, static_cast<int>(std::ceil(std::max({p0.y(), p1.y(), p2.y()}))));
      if (u0 > u1 || v0 > v1) continue;
      // The face's normal in the world (for shading: only its angle to the ray counts).
      const Eigen::Vector3f nw = (m.vertices[t[1]] - m.vertices[t[0]])
                                     .cross(m.vertices[t[2]] - m.vertices[t[0]])
                                     .normalized();
      for (int v = v0; v <= v1; ++v) {
        for (int u = u0; u <= u1; ++u) {
          // Barycentric weights of the pixel centre (screen space).
          const Eigen::Vector2f q(static_cast<float>(u), static_cast<float>(v));
          const float w0 = ((p1 - q).x() * (p2 - q).y() - (p1 - q).y() * (p2 - q).x()) / area;
          const float w1 = ((p2 - q).x() * (p0 - q).y() - (p2 - q).y() * (p0 - q).x()) / area;
          const float w2 = 1 - w0 - w1;
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          // Perspective-correct: 1/z is linear in screen space.
          const float iz = w0 / a.z() + w1 / bb.z() + w2 / c.z();
          const float z = 1 / iz;
          float& zb = b.z.at<float>(v, u);
          if (zb > 0 && zb <= z) continue;
          zb = z;
          const size_t i = static_cast<size_t>(v) * w + u;
          b.colour[i] = (w0 / a.z() * m.colours[t[0]] + w1 / bb.z() * m.colours[t[1]] +
                         w2 / c.z() * m.colours[t[2]]) *
                        z;
          b.normal[i] = nw;
          b.id[i] = static_cast<int>(k);
        }
      }
    }
  }
  return b;
}

}  // namespace

RenderedFrame RenderFrame(const io::CameraConfig& cam, const Eigen::Isometry3d& world_from_camera,
                          const std::vector<JointsWorld>& people, const BodyShape& shape,
                          const OfficeScene& scene, const DepthSensor& sensor, uint64_t seed,
                          uint64_t frame, const std::vector<Appearance>& looks) {
  cam.Check();
  shape.Check();
  sensor.Check();
  const int w = cam.width, h = cam.height;
  const Eigen::Isometry3d camera_from_world = world_from_camera.inverse();
  const Eigen::Matrix3d rot = world_from_camera.linear();
  const Eigen::Vector3d eye = world_from_camera.translation();

  RenderedFrame out;
  out.person_pixels.assign(people.size(), 0);
  std::vector<std::vector<Capsule>> bodies;
  // Per person: the pixel rectangle its capsules can cover (all pixels when it reaches behind
  // the camera).
  std::vector<cv::Rect> rect;
  std::vector<Appearance> look(people.size());
  std::copy_n(looks.begin(), std::min(looks.size(), people.size()), look.begin());
  std::vector<Eigen::Vector3d> facing;  // per person: (left hip - right hip) x up, horizontal
  for (const JointsWorld& q : people) {
    bodies.push_back(BodyCapsules(q, shape));
    Eigen::Vector3d left = q[J(Joint::kLeftHip)] - q[J(Joint::kRightHip)];
    left.z() = 0;
    const Eigen::Vector3d f = left.cross(Eigen::Vector3d::UnitZ());
    facing.push_back(f.norm() > 1e-9 ? Eigen::Vector3d(f.normalized()) : Eigen::Vector3d::UnitX());
    std::array<Eigen::Vector3d, geometry::kJointCount> jc;
    std::array<Eigen::Vector2d, geometry::kJointCount> jp;
    for (int j = 0; j < geometry::kJointCount; ++j) {
      jc[j] = camera_from_world * q[j];
      jp[j] = jc[j].z() > 1e-9 ? Eigen::Vector2d(cam.fx * jc[j].x() / jc[j].z() + cam.cx,
                                                 cam.fy * jc[j].y() / jc[j].z() + cam.cy)
                               : Eigen::Vector2d(kInf, kInf);
    }
    out.joints_camera_m.push_back(jc);
    out.joints_px.push_back(jp);
    double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
    bool behind = false;
    for (const Capsule& c : bodies.back())
      for (const Eigen::Vector3d* e : {&c.a, &c.b}) {
        const Eigen::Vector3d pc = camera_from_world * *e;
        if (pc.z() < c.radius + 0.05) {
          behind = true;
          continue;
        }
        const double rx = cam.fx * c.radius / (pc.z() - c.radius) + 2,
                     ry = cam.fy * c.radius / (pc.z() - c.radius) + 2;
        const double u = cam.fx * pc.x() / pc.z() + cam.cx, v = cam.fy * pc.y() / pc.z() + cam.cy;
        x0 = std::min(x0, u - rx);
        x1 = std::max(x1, u + rx);
        y0 = std::min(y0, v - ry);
        y1 = std::max(y1, v + ry);
      }
    if (behind) {
      rect.emplace_back(0, 0, w, h);
    } else {
      const int a = std::clamp(static_cast<int>(std::floor(x0)), 0, w),
                b = std::clamp(static_cast<int>(std::floor(y0)), 0, h),
                c = std::clamp(static_cast<int>(std::ceil(x1)) + 1, 0, w),
                d = std::clamp(static_cast<int>(std::ceil(y1)) + 1, 0, h);
      rect.emplace_back(a, b, std::max(0, c - a), std::max(0, d - b));
    }
  }

  const MeshBuffers meshes =
      scene.meshes.empty() ? MeshBuffers{} : RasteriseMeshes(scene.meshes, cam, camera_from_world);
  out.objects_mask = cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
  cv::Mat truth(h, w, CV_32FC1, cv::Scalar(0));
  out.intensity = cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
  out.bgr = cv::Mat(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  out.mask = cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d dc((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
      const double dc_norm = dc.norm();
      const Eigen::Vector3d d = rot * (dc / dc_norm);
      double best = kInf, albedo = 0;
      Eigen::Vector3d normal(0, 0, 1);
      Rgb colour(-1, -1, -1);  // negative: grey of the albedo
      const Capsule* hit = nullptr;
      int who = -1;
      if (scene.floor && d.z() < -1e-12) {
        const double t = -eye.z() / d.z();
        if (t > 0 && t < best) best = t, albedo = scene.floor_albedo, normal = {0, 0, 1};
      }
      for (const Box& b : scene.boxes) {
        Eigen::Vector3d n;
        const double t = HitBox(eye, d, b, &n);
        if (t < best) best = t, albedo = b.albedo, normal = n, colour = b.rgb, who = -1;
      }
      int object = -1;
      if (!meshes.id.empty()) {
        const size_t i = static_cast<size_t>(v) * w + u;
        const float z = meshes.z.at<float>(v, u);
        if (z > 0 && z * dc_norm < best) {
          best = z * dc_norm;
          colour = meshes.colour[i].cast<double>();
          albedo = colour.mean();
          normal = meshes.normal[i].cast<double>();
          object = meshes.id[i];
        }
      }
      for (size_t p = 0; p < bodies.size(); ++p) {
        if (!rect[p].contains(cv::Point(u, v))) continue;
        for (const Capsule& c : bodies[p]) {
          const double t = HitCapsule(eye, d, c);
          if (t < best) {
            best = t;
            who = static_cast<int>(p);
            normal = CapsuleNormal(eye + t * d, c);
            albedo = sensor.person_albedo;
            hit = &c;
            object = -1;
          }
        }
      }
      if (!std::isfinite(best)) continue;
      truth.at<float>(v, u) = static_cast<float>(best / dc_norm);  // camera-frame z
      const double shade = 0.25 + 0.75 * std::abs(normal.dot(d));
      out.intensity.at<uint8_t>(v, u) =
          static_cast<uint8_t>(std::clamp(255.0 * albedo * shade, 0.0, 255.0));
      if (hit) {
        const Appearance& a = look[who];
        switch (hit->part) {
          case Part::kHead:  // the face: the front of the head below the hairline
            colour = normal.dot(facing[who]) > 0.25 && normal.z() < 0.45 ? a.skin : a.hair;
            break;
          case Part::kSkin:
            colour = a.skin;
            break;
          case Part::kShirt:
            colour = a.shirt;
            break;
          case Part::kSleeve:
            colour = a.short_sleeves ? a.skin : a.shirt;
            break;
          case Part::kTrousers:
            colour = a.trousers;
            break;
          case Part::kShoes:
            colour = a.shoes;
            break;
        }
      }
      if (colour.minCoeff() < 0) colour.setConstant(albedo);
      cv::Vec3b& px = out.bgr.at<cv::Vec3b>(v, u);
      for (int k = 0; k < 3; ++k)
        px[2 - k] = static_cast<uint8_t>(std::clamp(255.0 * colour[k] * shade, 0.0, 255.0));
      if (who >= 0) {
        out.mask.at<uint8_t>(v, u) = static_cast<uint8_t>(std::min(255, who + 1));
        ++out.person_pixels[who];
      }
      if (object >= 0)
        out.objects_mask.at<uint8_t>(v, u) = static_cast<uint8_t>(std::min(255, object + 1));
    }

  // The sensor: range, edges, then disparity noise and quantisation.
  out.depth_m = cv::Mat(h, w, CV_32FC1, cv::Scalar(0));
  const double fb = cam.fx * sensor.baseline_m;
  const uint64_t fs = MixSeed(seed, frame);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const double z = truth.at<float>(v, u);
      if (!(z >= sensor.min_range_m && z <= sensor.max_range_m)) continue;
      bool edge = false;
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4 && !edge; ++k) {
        const int uu = u + du[k], vv = v + dv[k];
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        const double zn = truth.at<float>(vv, uu);
        edge = zn <= 0 || std::abs(zn - z) > sensor.edge_jump_ratio * z;
      }
      if (edge) continue;
      double zz = z;
      if (sensor.noise) {
        double disparity = fb / z;
        disparity += sensor.disparity_sigma_px * Gauss(fs, static_cast<uint64_t>(v) * w + u);
        if (sensor.disparity_step_px > 0)
          disparity = std::round(disparity / sensor.disparity_step_px) * sensor.disparity_step_px;
        if (disparity <= 0) continue;
        zz = fb / disparity;
      }
      out.depth_m.at<float>(v, u) = static_cast<float>(zz);
    }
  return out;
}

}  // namespace hsm::sim
