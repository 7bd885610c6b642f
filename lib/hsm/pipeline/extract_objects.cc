#include "hsm/pipeline/extract_objects.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/eval/object_eval.h"
#include "hsm/eval/report.h"
#include "hsm/geometry/pose.h"
#include "hsm/io/pcd.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/io/washington_crop.h"
#include "hsm/learn/object_classifier.h"
#include "hsm/perception/object_channels.h"
#include "hsm/perception/object_proposals.h"
#include "hsm/perception/planes.h"
#include "hsm/viz/planes.h"

namespace hsm::pipeline {
namespace {

namespace fs = std::filesystem;

struct Input {
  std::string path;   // the file (a TUM frame: the sequence folder and the frame)
  std::string name;   // its name in the outputs: relative to a folder input, without .pcd
  bool named = true;  // given by name (not found in a folder)
  std::shared_ptr<const io::RgbdSequence> sequence;  // a TUM RGB-D frame's sequence, else null
  size_t frame = 0;
  std::string crop;  // a Washington crop view's prefix (".../apple_1_1_1_"), else ""
};

constexpr std::string_view kCropSuffix = "_depthcrop.png";

bool IsCrop(const std::string& path) {
  return path.size() > kCropSuffix.size() &&
         path.compare(path.size() - kCropSuffix.size(), kCropSuffix.size(), kCropSuffix) == 0;
}

Input PcdInput(const std::string& path, std::string name, bool named) {
  Input in;
  in.path = path;
  in.name = std::move(name);
  in.named = named;
  return in;
}

// A crop view from its depth crop's path; name without the suffix.
Input CropInput(const std::string& path, const std::string& name, bool named) {
  Input in = PcdInput(path, name.substr(0, name.size() - kCropSuffix.size()), named);
  in.crop = path.substr(0, path.size() - kCropSuffix.size() + 1);  // keeps the '_'
  return in;
}

bool IsTumSequence(const fs::path& dir) {
  return fs::is_regular_file(dir / "rgb.txt") && fs::is_regular_file(dir / "depth.txt");
}

// The last component of a folder as given ("seq/", "../seq", "." all name the folder itself).
std::string FolderName(const std::string& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

// Every frame_stride-th frame of a TUM RGB-D sequence, named <name>/<rgb timestamp>.
void AddSequence(const std::string& dir, const std::string& name, bool named, int frame_stride,
                 std::vector<Input>* out) {
  const io::CameraConfig camera = io::CameraConfigOfSequence(dir);
  auto seq = std::make_shared<const io::RgbdSequence>(io::OpenRgbdSequence(dir, camera));
  for (size_t i = 0; i < seq->frames.size(); i += static_cast<size_t>(frame_stride)) {
    char t[32];
    std::snprintf(t, sizeof t, "%.6f", seq->frames[i].t_rgb);
    Input in = PcdInput(internal::Concat(dir, " ", seq->frames[i].Name(i)), name + "/" + t, named);
    in.sequence = seq;
    in.frame = i;
    out->push_back(std::move(in));
  }
}

// PCD files, TUM RGB-D sequences (folders holding rgb.txt and depth.txt) and crop views below a
// folder, named by their path below `root`.
void FindBelow(const fs::path& dir, const std::string& root, int frame_stride,
               std::vector<Input>* out) {
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir)) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  for (const fs::path& p : entries) {
    const std::string path = p.string();
    if (fs::is_directory(p)) {
      if (IsTumSequence(p)) {
        AddSequence(path, PathBelow(path, root), false, frame_stride, out);
      } else {
        FindBelow(p, root, frame_stride, out);
      }
    } else if (fs::is_regular_file(p) && IsCrop(path)) {
      out->push_back(CropInput(path, PathBelow(path, root), false));
    } else if (fs::is_regular_file(p) && p.extension() == ".pcd") {
      out->push_back(PcdInput(
          path, fs::path(PathBelow(path, root)).replace_extension().generic_string(), false));
    }
  }
}

// An output name must stay below the output folder: relative, without "." or ".." parts.
void CheckOutputName(const Input& in) {
  const fs::path n(in.name);
  bool ok = !in.name.empty() && n.is_relative();
  for (const auto& part : n) ok = ok && part != "." && part != ".." && !part.empty();
  HSM_CHECK(ok, UsageError, in.path, ": its outputs would be named '", in.name,
            "', which is not a path below the output folder");
}

std::vector<Input> FindClouds(const std::vector<std::string>& inputs, int frame_stride) {
  std::vector<Input> out;
  for (const std::string& in : inputs) {
    if (fs::is_directory(in) && IsTumSequence(in)) {
      AddSequence(in, FolderName(in), true, frame_stride, &out);
    } else if (fs::is_directory(in)) {
      std::vector<Input> found;
      FindBelow(in, in, frame_stride, &found);
      HSM_CHECK(!found.empty(), DataError, in,
                ": no .pcd file, TUM RGB-D sequence (rgb.txt, depth.txt) or object crop "
                "(*_depthcrop.png) in this folder");
      std::sort(found.begin(), found.end(),
                [](const Input& a, const Input& b) { return a.name < b.name; });
      out.insert(out.end(), found.begin(), found.end());
    } else if (IsCrop(in)) {
      out.push_back(CropInput(in, fs::path(in).filename().string(), true));
    } else {
      out.push_back(PcdInput(in, fs::path(in).stem().string(), true));
    }
  }
  for (const Input& i : out) CheckOutputName(i);
  std::vector<std::string> names;
  for (const Input& i : out) names.push_back(i.name);
  std::sort(names.begin(), names.end());
  const auto dup = std::adjacent_find(names.begin(), names.end());
  HSM_CHECK(dup == names.end(), UsageError, "two inputs are both named '",
            dup == names.end() ? "" : *dup, "' in the outputs: give them from different folders");
  return out;
}

Json PlaneJson(const perception::Plane& p) {
  return {{"kind", std::string(perception::PlaneKindName(p.kind))},
          {"points", p.inliers.size()},
          {"normal", {p.normal.x(), p.normal.y(), p.normal.z()}},
          {"offset_m", p.offset},
          {"centroid", {p.centroid.x(), p.centroid.y(), p.centroid.z()}},
          {"height_m", p.height_m},
          {"area_m2", p.area_m2},
          {"extent_m", {p.extent_m.x(), p.extent_m.y()}},
          {"cluttered", p.cluttered}};
}

// Proposals on every table plane, the table (the largest) first; a proposal that shares points
// with one already taken (above two tables' hulls) is left out.
std::vector<perception::ObjectProposal> ProposeOnTables(const io::PointCloud& cloud,
                                                        const perception::PlaneSegmentation& s,
                                                        const perception::ObjectProposalOptions& o,
                                                        double focal) {
  std::vector<perception::ObjectProposal> out;
  if (s.table < 0) return out;
  std::vector<int> order{s.table};
  for (size_t k = 0; k < s.planes.size(); ++k)
    if (s.planes[k].kind == perception::PlaneKind::kTable && static_cast<int>(k) != s.table)
      order.push_back(static_cast<int>(k));
  std::vector<char> taken(cloud.size(), 0);
  for (int k : order)
    for (perception::ObjectProposal& p : perception::ProposeObjects(cloud, s, k, o, focal)) {
      if (std::any_of(p.points.begin(), p.points.end(), [&](int i) { return taken[i]; })) continue;
      for (int i : p.points) taken[i] = 1;
      out.push_back(std::move(p));
    }
  return out;
}

Json ProposalJson(const perception::ObjectProposal& p) {
  return {{"class", nullptr},  // unclassified (no --model): a proposal of an object
          {"confidence", nullptr},
          {"points", p.points.size()},
          {"centroid", {p.centroid.x(), p.centroid.y(), p.centroid.z()}},
          {"height_m", p.height_m},
          {"footprint_m", {p.footprint_m.x(), p.footprint_m.y()}},
          {"support", p.support}};
}

// "extent_m": the points' bounding box in the camera frame; with a camera pose, "map": their
// centroid and bounding box in the map and "theta", the heading from the object to the camera
// (the side the camera saw).
void AddExtents(const io::PointCloud& cloud, const std::vector<int>& points,
                const std::optional<Eigen::Isometry3d>& pose, Json* o) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo, mlo = lo, mhi = hi;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  long n = 0;
  for (int i : points) {
    if (!cloud.Valid(static_cast<size_t>(i))) continue;
    const Eigen::Vector3d p = cloud.Point(static_cast<size_t>(i));
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    if (pose) {
      const Eigen::Vector3d m = *pose * p;
      mlo = mlo.cwiseMin(m), mhi = mhi.cwiseMax(m);
      sum += m;
    }
    ++n;
  }
  if (n == 0) return;
  const Eigen::Vector3d e = hi - lo;
  (*o)["extent_m"] = {e.x(), e.y(), e.z()};
  if (!pose) return;
  const Eigen::Vector3d c = sum / static_cast<double>(n), me = mhi - mlo;
  const Eigen::Vector3d cam = pose->translation();
  (*o)["map"] = {{"centroid", {c.x(), c.y(), c.z()}},
                 {"extent_m", {me.x(), me.y(), me.z()}},
                 {"theta", std::atan2(cam.y() - c.y(), cam.x() - c.x())}};
}

// The crop margin around a proposal, as hsm train objects cuts mOSD's objects.
constexpr int kCropMarginPx = 8;

// The numbers of a comma-separated flag value; UsageError naming the flag and what it expects.
std::vector<double> ParseNumbers(const std::string& text, const std::string& flag,
                                 const std::string& expected) {
  std::vector<double> v;
  size_t a = 0;
  while (a <= text.size()) {
    const size_t b = std::min(text.find(',', a), text.size());
    const std::string item = text.substr(a, b - a);
    double x = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), x);
    HSM_CHECK(ec == std::errc() && end == item.data() + item.size() && std::isfinite(x), UsageError,
              flag, ": '", item, "' is not a number (expected ", expected, ")");
    v.push_back(x);
    a = b + 1;
  }
  return v;
}

io::Intrinsics ParseIntrinsics(const std::string& text) {
  const std::vector<double> v =
      ParseNumbers(text, "--intrinsics", "fx,fy,cx,cy,width,height in pixels");
  HSM_CHECK(v.size() == 6 && v[0] > 0 && v[1] > 0 && v[4] >= 1 && v[5] >= 1 &&
                v[4] <= io::kMaxGridSide && v[5] <= io::kMaxGridSide && v[4] == std::floor(v[4]) &&
                v[5] == std::floor(v[5]),
            UsageError,
            "--intrinsics needs fx,fy,cx,cy,width,height (pixels; focal lengths > 0, a whole "
            "image size of 1 to ",
            io::kMaxGridSide, " pixels a side)");
  return {v[0], v[1], v[2], v[3], static_cast<int>(v[4]), static_cast<int>(v[5])};
}

Eigen::Isometry3d ParseCameraPose(const std::string& text) {
  const std::vector<double> v =
      ParseNumbers(text, "--camera-pose", "x,y,z,yaw,pitch[,roll]: metres and degrees");
  HSM_CHECK(v.size() == 5 || v.size() == 6, UsageError,
            "--camera-pose needs x,y,z,yaw,pitch[,roll] (metres, degrees), got ", v.size(),
            " values");
  HSM_CHECK(std::abs(v[4]) < 90, UsageError, "--camera-pose: pitch must be in (-90, 90) degrees");
  const double d = M_PI / 180;
  return geometry::CameraInMap({v[0], v[1], v[2]}, v[3] * d, v[4] * d, v.size() > 5 ? v[5] * d : 0);
}

}  // namespace

void RunExtractObjects(const ExtractObjectsOptions& f) {
  SetQuiet(f.run.quiet);
  Config cfg = LoadConfig(f.run);
  perception::PlaneOptions po;
  perception::ReadPlaneOptions(cfg.Child("planes"), &po);
  perception::ObjectProposalOptions oo;
  perception::ReadObjectProposalOptions(cfg.Child("objects"), &oo);
  cfg.Finish();
  HSM_CHECK(std::isfinite(f.focal_px) && f.focal_px > 0, UsageError,
            "--focal-px must be > 0 pixels, got ", f.focal_px);
  HSM_CHECK(f.labels.empty() || f.labels == "mosd", UsageError,
            "--labels must be mosd (or absent), got '", f.labels, "'");
  const bool score = !f.labels.empty();
  std::optional<io::Intrinsics> intrinsics;
  if (!f.intrinsics.empty()) intrinsics = ParseIntrinsics(f.intrinsics);
  std::optional<Eigen::Isometry3d> camera_pose;
  if (!f.camera_pose.empty()) camera_pose = ParseCameraPose(f.camera_pose);
  std::optional<learn::ObjectClassifier> model;
  if (!f.model.empty()) {
    const Json j = ReadJsonFile(f.model);
    try {
      model = learn::ObjectClassifier::FromJson(j);
    } catch (const Json::exception& e) {
      throw DataError(f.model + ": not an object model: " + e.what());
    } catch (const Error& e) {
      throw DataError(f.model + ": " + e.what());
    }
  }
  HSM_CHECK(f.frame_stride >= 1, UsageError, "--frame-stride must be >= 1");
  const std::vector<Input> clouds = FindClouds(f.inputs, f.frame_stride);
  MakeDirs(f.run.out);

  std::string lines, object_lines;
  Json per_cloud = Json::array();
  std::string md = internal::Concat(
      "# Planes and objects\n\n| cloud | planes | floor | walls | tables | up (camera frame) | "
      "objects |",
      score ? " table IoU | objects matched / labelled |" : "",
      "\n| --- | ---: | ---: | ---: | ---: | --- | ---: |", score ? " ---: | ---: |" : "", "\n");
  eval::ObjectScore objects_score;
  long objects_found = 0;
  double iou_sum = 0, iou_min = 1;
  long scored = 0;
  double seconds = 0;
  std::vector<std::string> skipped;  // unorganised clouds found in folders
  std::map<std::string, long> class_counts;
  std::vector<std::string> skipped_frames;  // bad frames of sequences found in folders
  Progress bar("extract objects", f.run.quiet ? 0 : static_cast<long long>(clouds.size()));
  for (size_t k = 0; k < clouds.size(); ++k) {
    const Input& in = clouds[k];
    io::PointCloud cloud;
    double focal = f.focal_px;
    if (in.sequence) {
      // A bad frame of a sequence found in a folder is skipped and listed; of a sequence given
      // by name, it stops the run.
      io::RgbdImages images;
      try {
        images = io::LoadRgbdFrame(*in.sequence, in.frame);
      } catch (const DataError& e) {
        if (in.named) throw;
        LogWarning(internal::Concat("skipped: ", e.what()));
        skipped_frames.push_back(e.what());
        bar.Update(static_cast<long long>(k + 1));
        continue;
      }
      cloud = io::RgbdToCloud(images, in.sequence->camera);
      focal = in.sequence->camera.fx;
    } else if (!in.crop.empty()) {
      const io::WashingtonIntrinsics k;
      cloud = io::ReadWashingtonView(in.crop, k).cloud;
      focal = k.f_px;
    } else {
      cloud = io::ReadPcd(in.path);
    }
    Json regridded;
    if (!cloud.organised()) {
      // A list of points has lost the camera's pixel grid that the segmentation works on: put
      // it back with the given intrinsics, or with those its points' lattice shows.
      std::optional<io::Intrinsics> kin = intrinsics;
      if (!kin) kin = io::FitLattice(cloud);
      if (!kin) {
        const std::string why = internal::Concat(
            in.path, ": the cloud is not organised (", cloud.width, " x ", cloud.height,
            ") and its points do not lie on a camera's pixel lattice: give --intrinsics "
            "fx,fy,cx,cy,width,height to re-grid it");
        HSM_CHECK(!in.named, DataError, why);
        LogWarning("skipped: " + why);
        skipped.push_back(in.path);
        bar.Update(static_cast<long long>(k + 1));
        continue;
      }
      long dropped = 0;
      cloud = io::Regrid(cloud, *kin, in.path, &dropped);
      focal = kin->fx;
      regridded = {{"fx", kin->fx},         {"fy", kin->fy},
                   {"cx", kin->cx},         {"cy", kin->cy},
                   {"width", kin->width},   {"height", kin->height},
                   {"fitted", !intrinsics}, {"dropped_points", dropped}};
    }
    const auto t0 = std::chrono::steady_clock::now();
    perception::PlaneSegmentation s;
    std::vector<perception::ObjectProposal> proposals;
    if (!in.crop.empty()) {
      // A crop is one object's view: its mask is the object, there are no planes to find.
      perception::ObjectProposal p;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (size_t i = 0; i < cloud.size(); ++i) {
        if (!cloud.Valid(i) || cloud.label[i] == 0) continue;
        p.points.push_back(static_cast<int>(i));
        sum += cloud.Point(i);
      }
      HSM_CHECK(!p.points.empty(), DataError, in.path, ": the crop's mask has no point with depth");
      p.centroid = sum / static_cast<double>(p.points.size());
      proposals.push_back(std::move(p));
    } else {
      try {
        s = perception::SegmentPlanes(cloud, po, focal);
      } catch (const DataError& e) {
        throw DataError(in.path + ": " + e.what());
      }
      proposals = ProposeOnTables(cloud, s, oo, focal);
    }
    std::vector<std::string> classes(proposals.size());
    std::vector<double> confidence(proposals.size(), 0);
    if (model) {
      for (size_t j = 0; j < proposals.size(); ++j) {
        const std::string name = internal::Concat(in.path, ": object ", j);
        std::vector<double> p;
        const int c = model->Predict(
            perception::ObjectCrop(cloud, proposals[j].points, kCropMarginPx, name), name, &p);
        classes[j] = model->categories[static_cast<size_t>(c)];
        confidence[j] = p[static_cast<size_t>(c)];
        ++class_counts[classes[j]];
      }
    }
    seconds += SecondsSince(t0);
    objects_found += static_cast<long>(proposals.size());
    for (size_t j = 0; j < proposals.size(); ++j) {
      Json o = ProposalJson(proposals[j]);
      if (model) {
        o["class"] = classes[j];
        o["confidence"] = confidence[j];
      }
      o["cloud"] = in.name;
      o["object"] = j;
      o["source"] = in.crop.empty() ? "proposal" : "crop";
      AddExtents(cloud, proposals[j].points, camera_pose, &o);
      object_lines += o.dump() + "\n";
    }
    // The table and desk surfaces are objects of the scene too (thesis §2.3.2: large structures
    // are named by rules, not recognition): one record per table plane.
    for (size_t k = 0, n = proposals.size(); k < s.planes.size(); ++k) {
      const perception::Plane& pl = s.planes[k];
      if (pl.kind != perception::PlaneKind::kTable) continue;
      Json o = {{"cloud", in.name},
                {"object", n++},
                {"source", "plane"},
                {"class", "table"},
                {"confidence", nullptr},
                {"points", pl.inliers.size()},
                {"centroid", {pl.centroid.x(), pl.centroid.y(), pl.centroid.z()}},
                {"height_m", pl.height_m},
                {"footprint_m", {pl.extent_m.x(), pl.extent_m.y()}},
                {"support", k}};
      AddExtents(cloud, pl.inliers, camera_pose, &o);
      object_lines += o.dump() + "\n";
    }
    Json rec = {{"cloud", in.name},
                {"file", in.path},
                {"width", cloud.width},
                {"height", cloud.height},
                {"up", {s.up.x(), s.up.y(), s.up.z()}},
                {"up_from_plane", s.up_from_plane},
                {"floor", s.floor},
                {"focal_px", focal}};
    if (!regridded.is_null()) rec["regridded"] = regridded;
    Json planes = Json::array();
    int walls = 0, tables = 0;
    for (const auto& p : s.planes) {
      planes.push_back(PlaneJson(p));
      walls += p.kind == perception::PlaneKind::kWall;
      tables += p.kind == perception::PlaneKind::kTable;
    }
    rec["planes"] = planes;
    rec["table"] = s.table;
    rec["objects"] = proposals.size();
    std::string iou_cell;
    // Nothing to score against: no labels, or a crop's (its mask, not mOSD's scheme).
    const bool scorable = !cloud.label.empty() && in.crop.empty();
    if (score && !scorable) iou_cell = " - | - |";
    if (score && scorable) {
      double iou = 0;
      try {
        iou = eval::MosdTableIoU(s.table >= 0 ? s.planes[s.table].inliers : std::vector<int>{},
                                 cloud.label);
      } catch (const DataError& e) {
        throw DataError(in.path + ": " + e.what());
      }
      rec["table_iou"] = iou;
      iou_sum += iou;
      iou_min = std::min(iou_min, iou);
      ++scored;
      const eval::ObjectScore os = eval::ScoreProposals(proposals, eval::MosdObjects(cloud.label));
      rec["object_score"] = os.ToJson();
      objects_score += os;
      iou_cell =
          internal::Concat(" ", eval::Fixed(iou, 4), " | ", os.matched, " / ", os.objects, " |");
    }
    lines += rec.dump() + "\n";
    per_cloud.push_back(rec);
    const std::string png = JoinPath(f.run.out, in.name + ".png");
    MakeDirs(DirName(png));
    viz::RenderPlanes(cloud, s, proposals, in.name, png, classes);
    md += internal::Concat("| ", in.name, " | ", s.planes.size(), " | ", s.floor ? "yes" : "no",
                           " | ", walls, " | ", tables, " | ", eval::Fixed(s.up.x(), 2), ", ",
                           eval::Fixed(s.up.y(), 2), ", ", eval::Fixed(s.up.z(), 2), " | ",
                           proposals.size(), " |", iou_cell, "\n");
    bar.Update(static_cast<long long>(k + 1));
  }
  bar.Finish();
  AtomicWriteFile(JoinPath(f.run.out, "planes.jsonl"), lines);
  AtomicWriteFile(JoinPath(f.run.out, "objects.jsonl"), object_lines);
  Json summary = JsonHeader("objects-extract", 1);
  summary["clouds"] = per_cloud.size();
  summary["skipped_unorganised"] = skipped;
  summary["skipped_frames"] = skipped_frames;
  summary["options"] = {{"planes", po.ToJson()}, {"objects", oo.ToJson()}};
  summary["objects"] = objects_found;
  summary["focal_px"] = f.focal_px;
  if (model) {
    summary["model"] = f.model;
    summary["classes"] = class_counts;
  }
  HSM_CHECK(!per_cloud.empty(), DataError, "no organised cloud among the inputs (", skipped.size(),
            " skipped)");
  summary["ms_per_cloud"] = 1000 * seconds / static_cast<double>(per_cloud.size());
  if (!skipped.empty())
    md += internal::Concat("\nSkipped (not organised): ", Joined(skipped), ".\n");
  HSM_CHECK(!score || scored > 0, DataError,
            "--labels: none of the clouds has a label field to score against");
  if (score) {
    summary["labels"] = f.labels;
    summary["scored_clouds"] = scored;
    summary["table_iou"] = {{"mean", iou_sum / static_cast<double>(scored)}, {"min", iou_min}};
    summary["object_score"] = objects_score.ToJson();
    md += internal::Concat(
        "\nTable plane against the labelled table (", scored, " labelled clouds): mean IoU ",
        eval::Fixed(iou_sum / static_cast<double>(scored), 4), ", lowest ", eval::Fixed(iou_min, 4),
        ".\nObject proposals against the labelled objects (one-to-one at "
        "point IoU >= 0.5): precision ",
        eval::Fixed(objects_score.Precision(), 3), ", recall ",
        eval::Fixed(objects_score.Recall(), 3), ", F1 ", eval::Fixed(objects_score.F1(), 3), " (",
        objects_score.matched, " of ", objects_score.objects, " objects, ", objects_score.proposals,
        " proposals; over-segmented ", objects_score.over, ", under-segmented ",
        objects_score.under, ").\n");
  }
  if (model) {
    std::vector<std::string> counts;
    for (const auto& [c, n] : class_counts) counts.push_back(internal::Concat(c, " ", n));
    md += internal::Concat("\nProposals classified by ", f.model, ": ",
                           counts.empty() ? "none" : Joined(counts), ".\n");
  }
  WriteJsonFile(JoinPath(f.run.out, "summary.json"), summary);
  AtomicWriteFile(JoinPath(f.run.out, "summary.md"), md);
  WriteProvenance(f.run.out, {{"planes", po.ToJson()},
                              {"objects", oo.ToJson()},
                              {"focal_px", f.focal_px},
                              {"labels", f.labels},
                              {"model", f.model},
                              {"camera_pose", f.camera_pose},
                              {"inputs", f.inputs}});
  LogInfo(internal::Concat(per_cloud.size(), " clouds, ",
                           eval::Fixed(1000 * seconds / static_cast<double>(per_cloud.size()), 0),
                           " ms per cloud; report: ", JoinPath(f.run.out, "summary.md")));
}

}  // namespace hsm::pipeline
