#include "hsm/pipeline/render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/io/image.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/io/skeleton_reader.h"
#include "hsm/io/timeline.h"
#include "hsm/sim/rgbd_render.h"

namespace hsm::pipeline {
namespace {

uint64_t Mix(uint64_t a, uint64_t b) {
  uint64_t z = a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::string Stamp(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

Json JointsJson(const std::array<Eigen::Vector3d, geometry::kJointCount>& cam,
                const std::array<Eigen::Vector2d, geometry::kJointCount>& px) {
  Json c = Json::array(), p = Json::array();
  for (int j = 0; j < geometry::kJointCount; ++j) {
    c.push_back({cam[j].x(), cam[j].y(), cam[j].z()});
    if (std::isfinite(px[j].x()))
      p.push_back({px[j].x(), px[j].y()});
    else
      p.push_back(nullptr);
  }
  return {{"camera_m", c}, {"pixel", p}};
}

}  // namespace

void RunRender(const RenderCommandOptions& f) {
  SetQuiet(f.run.quiet);
  HSM_CHECK(f.views >= 1 && f.views <= 720, UsageError, "--views must be in 1..720, got ", f.views);
  HSM_CHECK(std::isfinite(f.radius_m) && f.radius_m > 0.3, UsageError,
            "--radius must be > 0.3 m, got ", f.radius_m);
  HSM_CHECK(f.people == 1 || f.people == 2, UsageError, "--people must be 1 or 2, got ", f.people);
  HSM_CHECK(f.stride >= 1, UsageError, "--stride must be >= 1, got ", f.stride);
  HSM_CHECK(f.max_frames >= 0, UsageError, "--max-frames must be >= 0, got ", f.max_frames);
  HSM_CHECK(f.max_sequences >= 0, UsageError, "--max-sequences must be >= 0, got ",
            f.max_sequences);
  Config cfg = LoadConfig(f.run);
  io::CameraConfig cam;
  io::ReadCameraConfig(cfg.Child("camera"), &cam);
  sim::BodyShape body;
  sim::DepthSensor sensor;
  sim::ReadRenderOptions(cfg.Child("render"), &body, &sensor);
  cfg.Finish();
  try {
    cam.Check();
  } catch (const ConfigError& e) {
    throw ConfigError(f.run.config + ": " + e.what());
  }
  const io::SkeletonDataset ds =
      io::LoadSkeletonDataset(f.skeletons, io::ParseSkeletonFormat(f.format), f.labels);
  // With --mapping, only the sequences whose activity it sends to a context.
  std::vector<char> wanted(ds.sequences.size(), 1);
  if (!f.mapping.empty()) {
    std::vector<std::string> activities;
    for (const auto& s : ds.sequences)
      if (std::find(activities.begin(), activities.end(), s.activity) == activities.end())
        activities.push_back(s.activity);
    const io::LabelMapping m = io::LoadLabelMapping(f.mapping, activities, true);
    for (size_t i = 0; i < ds.sequences.size(); ++i) {
      const auto it = std::find(activities.begin(), activities.end(), ds.sequences[i].activity);
      wanted[i] = m.index[it - activities.begin()] >= 0;
    }
  }
  // --sequence: a comma-separated list of ids, each of which must be in the data set.
  std::vector<std::string> ids;
  for (size_t a = 0; !f.sequence.empty() && a <= f.sequence.size();) {
    const size_t b = std::min(f.sequence.find(',', a), f.sequence.size());
    if (b > a) ids.push_back(f.sequence.substr(a, b - a));
    a = b + 1;
  }
  for (const std::string& id : ids)
    HSM_CHECK(std::any_of(ds.sequences.begin(), ds.sequences.end(),
                          [&](const geometry::SkeletonSequence& s) { return s.id == id; }),
              UsageError, "--sequence '", id, "' is not in ", f.skeletons, " (",
              ds.sequences.size(), " sequences)");
  std::vector<size_t> chosen;
  for (size_t i = 0; i < ds.sequences.size(); ++i)
    if (ids.empty() ? wanted[i] && (f.max_sequences == 0 ||
                                    static_cast<int>(chosen.size()) < f.max_sequences)
                    : std::find(ids.begin(), ids.end(), ds.sequences[i].id) != ids.end())
      chosen.push_back(i);
  HSM_CHECK(!chosen.empty(), UsageError, "no sequence of ", f.skeletons, " has an activity that ",
            f.mapping, " maps to a context (", ds.sequences.size(), " sequences)");
  HSM_CHECK(f.people == 1 || ds.sequences.size() >= 2, UsageError,
            "--people 2 needs a second sequence in ", f.skeletons);

  long long total = 0;
  auto frames_of = [&](const geometry::SkeletonSequence& s) {
    long long n = (static_cast<long long>(s.frames.size()) + f.stride - 1) / f.stride;
    return f.max_frames > 0 ? std::min<long long>(n, f.max_frames) : n;
  };
  for (size_t i : chosen) total += frames_of(ds.sequences[i]) * f.views;
  Progress bar("render", f.run.quiet ? 0 : total);
  long long done = 0;
  const sim::OfficeScene scene = sim::DefaultOfficeScene();
  Json index = JsonHeader("render", 1);
  index["sequences"] = Json::array();
  for (size_t si : chosen) {
    const geometry::SkeletonSequence& s = ds.sequences[si];
    HSM_CHECK(!s.frames.empty(), DataError, s.source, ": sequence ", s.id, " has no frames");
    // The person at the origin facing +x; a second one (the next sequence) 2.3 m away, outside
    // the camera's circle and clear of the furniture, facing the first, moving as recorded.
    const sim::Placement place = sim::PlaceOnFloor(s.frames[0], s.up_hint, {0, 0}, 0.0);
    const geometry::SkeletonSequence* other =
        f.people == 2 ? &ds.sequences[(si + 1) % ds.sequences.size()] : nullptr;
    sim::Placement other_place;
    // Each sequence's person keeps its colours in every view and as the second person.
    std::vector<sim::Appearance> looks = {sim::AppearanceFromSeed(Mix(f.run.seed, si))};
    if (other)
      looks.push_back(sim::AppearanceFromSeed(Mix(f.run.seed, (si + 1) % ds.sequences.size())));
    const Eigen::Vector2d other_xy(1.2, 2.0);
    if (other)
      other_place = sim::PlaceOnFloor(other->frames[0], other->up_hint, other_xy,
                                      std::atan2(-other_xy.y(), -other_xy.x()));
    Json seq_json = {{"id", s.id},
                     {"person", s.person},
                     {"activity", s.activity},
                     {"source", s.source},
                     {"views", Json::array()}};
    for (int k = 0; k < f.views; ++k) {
      const double phi = (f.view_offset_deg * M_PI / 180.0) + 2 * M_PI * k / f.views;
      const Eigen::Vector3d eye(f.radius_m * std::cos(phi), f.radius_m * std::sin(phi),
                                cam.height_m);
      // Towards the person's vertical axis, tilted down by pitch_deg, rolled by roll_deg.
      const double tilt = cam.pitch_deg * M_PI / 180.0;
      const Eigen::Vector3d target(0, 0, cam.height_m - f.radius_m * std::tan(tilt));
      Eigen::Isometry3d pose = sim::LookAt(eye, target);
      pose.linear() =
          pose.linear() * Eigen::AngleAxisd(cam.roll_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ())
                              .toRotationMatrix();
      char view_name[32];
      std::snprintf(view_name, sizeof view_name, "view%03d", k);
      const std::string dir = JoinPath(JoinPath(f.run.out, s.id), view_name);
      io::RgbdSequenceWriter writer(dir, cam);
      MakeDirs(JoinPath(dir, "mask"));
      std::string skel;
      const uint64_t seed = Mix(Mix(f.run.seed, si), static_cast<uint64_t>(k));
      long long n = 0;
      for (size_t fi = 0; fi < s.frames.size(); fi += f.stride) {
        if (f.max_frames > 0 && n >= f.max_frames) break;
        std::vector<sim::JointsWorld> people = {sim::ToWorld(s.frames[fi], place)};
        if (other) {
          const size_t oi = std::min(fi, other->frames.size() - 1);
          people.push_back(sim::ToWorld(other->frames[oi], other_place));
        }
        const sim::RenderedFrame r =
            sim::RenderFrame(cam, pose, people, body, scene, sensor, seed, fi, looks);
        // The time as the TUM lists and file names carry it (microseconds).
        const double t = std::stod(Stamp(s.t0_s + s.time_s[fi]));
        writer.Write(t, r.bgr, r.depth_m);
        io::WritePng(JoinPath(dir, "mask/" + Stamp(t) + ".png"), r.mask);
        Json rec = {{"t", t},
                    {"frame", s.frame_number.empty() ? static_cast<long>(fi) : s.frame_number[fi]},
                    {"mask", "mask/" + Stamp(t) + ".png"},
                    {"people", Json::array()}};
        for (size_t p = 0; p < people.size(); ++p) {
          Json pj = JointsJson(r.joints_camera_m[p], r.joints_px[p]);
          pj["id"] = static_cast<int>(p + 1);
          pj["sequence"] = p == 0 ? s.id : other->id;
          pj["activity"] = p == 0 ? s.activity : other->activity;
          pj["mask_pixels"] = r.person_pixels[p];
          rec["people"].push_back(pj);
        }
        skel += rec.dump() + "\n";
        ++n;
        bar.Update(++done);
      }
      writer.Close();
      AtomicWriteFile(JoinPath(dir, "skeleton.jsonl"), skel);
      Json world_from_camera = Json::array();
      const Eigen::Matrix4d m = pose.matrix();
      for (int a = 0; a < 4; ++a) world_from_camera.push_back({m(a, 0), m(a, 1), m(a, 2), m(a, 3)});
      seq_json["views"].push_back({{"dir", JoinPath(s.id, view_name)},
                                   {"angle_deg", phi * 180.0 / M_PI},
                                   {"frames", n},
                                   {"world_from_camera", world_from_camera}});
    }
    index["sequences"].push_back(seq_json);
  }
  bar.Finish();
  WriteJsonFile(JoinPath(f.run.out, "render.json"), index);
  WriteProvenance(f.run.out, {{"skeletons", f.skeletons},
                              {"format", f.format},
                              {"mapping", f.mapping},
                              {"camera", cam.ToJson()},
                              {"views", f.views},
                              {"radius_m", f.radius_m},
                              {"people", f.people},
                              {"stride", f.stride},
                              {"seed", f.run.seed}});
  LogInfo("rendered " + std::to_string(done) + " frames of " + std::to_string(chosen.size()) +
          " sequence(s) x " + std::to_string(f.views) + " views into " + f.run.out);
}

}  // namespace hsm::pipeline
