// hsm extract rgbd: depth human detection and tracking (thesis §4.1.2.2) over TUM RGB-D
// sequences, with precision / recall against the renderer's masks when present.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include "common.h"
#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/eval/rgbd_extract.h"
#include "hsm/io/observation_log.h"
#include "hsm/io/timeline.h"

namespace hsm::app {
namespace {

struct ExtractRgbdFlags {
  CommonFlags common;
  std::vector<std::string> inputs;
  bool skip_bad = false;
  std::string model, place = "rgbd", mapping;
  double start = 0;
  bool back_to_back = false;
};

// The context of each rendered person id of a view (skeleton.jsonl's activity through the
// mapping); empty when the view has no skeleton.jsonl.
std::map<int, std::string> TruthContexts(const std::string& dir, const std::string& mapping_path,
                                         const LabelSet& labels) {
  std::map<int, std::string> out;
  const std::string path = JoinPath(dir, "skeleton.jsonl");
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) return out;
  std::map<int, std::string> activity;
  try {
    const Json first = Json::parse(line);  // named: a temporary's member would dangle
    for (const Json& p : first.at("people"))
      activity[p.at("id").get<int>()] = p.at("activity").get<std::string>();
  } catch (const Json::exception& e) {
    throw DataError(path + ":1: " + e.what());
  }
  std::vector<std::string> names;
  for (const auto& [id, a] : activity)
    if (std::find(names.begin(), names.end(), a) == names.end()) names.push_back(a);
  const io::LabelMapping m = io::LoadLabelMapping(mapping_path, names, true);
  HSM_CHECK(m.to == labels, UsageError, mapping_path, ": its labels differ from the model's");
  for (const auto& [id, a] : activity) {
    const int c = m.index[std::find(names.begin(), names.end(), a) - names.begin()];
    if (c >= 0) out[id] = labels.name(c);
  }
  return out;
}

// The sequence folders under `path`: itself when it has rgb.txt, else every folder below it
// (sorted) that has one.
std::vector<std::string> SequenceDirs(const std::string& path) {
  namespace fs = std::filesystem;
  HSM_CHECK(fs::is_directory(path), IoError, path, ": not a folder");
  if (fs::exists(fs::path(path) / "rgb.txt")) return {path};
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(path))
    if (e.is_regular_file() && e.path().filename() == "rgb.txt")
      out.push_back(e.path().parent_path().string());
  std::sort(out.begin(), out.end());
  HSM_CHECK(!out.empty(), DataError, path, ": no rgb.txt in it or in any folder below it");
  return out;
}

std::string Pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

void RunExtractRgbd(const ExtractRgbdFlags& f) {
  SetQuiet(f.common.quiet);
  Config cfg = LoadConfig(f.common);
  io::CameraConfig fallback;
  io::ReadCameraConfig(cfg.Child("camera"), &fallback);
  const bool camera_given = cfg.Has("camera");
  eval::RgbdExtractOptions o;
  perception::ReadHumanDetectionOptions(cfg.Child("detection"), &o.detection);
  perception::ReadTrackerOptions(cfg.Child("tracking"), &o.tracking);
  const Config ec = cfg.Child("extract");
  ec.Get("min_truth_pixels", &o.min_truth_pixels);
  ec.Get("iou_threshold", &o.iou_threshold);
  double window_s = 1.0, every_s = 1.0;
  std::string source = "hog";
  ec.Get("window_s", &window_s);
  ec.Get("every_s", &every_s);
  ec.Get("source", &source);
  perception::ReadHogOptions(cfg.Child("hog"), &o.hog);
  cfg.Finish();
  HSM_CHECK(std::isfinite(window_s) && window_s >= 0 && std::isfinite(every_s) && every_s >= 0,
            UsageError, "extract.window_s and extract.every_s must be >= 0");
  HSM_CHECK(!source.empty(), UsageError, "extract.source must not be empty");
  HSM_CHECK(!f.place.empty(), UsageError, "--place must not be empty");
  HSM_CHECK(std::isfinite(f.start), UsageError, "--start must be a finite number of seconds");
  HSM_CHECK(f.mapping.empty() || !f.model.empty(), UsageError,
            "--mapping gives the evidence's ground truth: it needs --model");
  std::optional<eval::HogModel> model;
  if (!f.model.empty()) {
    model = eval::HogModel::FromJsonFile(f.model);
    o.model = &*model;
  }
  o.skip_bad = f.skip_bad;
  o.Check();
  std::vector<std::string> dirs;
  for (const auto& in : f.inputs)
    for (const auto& d : SequenceDirs(in)) dirs.push_back(d);

  MakeDirs(f.common.out);
  std::string lines;
  const perception::HogExtractor hog(model ? model->hog : o.hog);
  std::string csv = "sequence,t,track,truth,head_height_m,speed_m_s";
  for (int j = 0; j < hog.dim(); ++j) csv += ",hog_" + std::to_string(j);
  csv += "\n";
  std::vector<TimedRecord> frame_records, evidence;
  long long scored = 0, correct = 0;
  double next_start = 0;  // --back-to-back: where the next sequence's evidence starts
  Json per = Json::array();
  eval::DetectionScore pooled;
  bool any_score = false;
  long long frames = 0, skipped = 0;
  double detect_s = 0, hog_s = 0;
  const auto t0 = std::chrono::steady_clock::now();
  Progress bar("extract rgbd", f.common.quiet ? 0 : static_cast<long long>(dirs.size()));
  for (size_t k = 0; k < dirs.size(); ++k) {
    const std::string& d = dirs[k];
    // The camera: --config's camera: section, else the sequence's camera.yaml, else defaults.
    const io::CameraConfig cam = camera_given ? fallback : io::CameraConfigOfSequence(d, fallback);
    const io::RgbdSequence seq = io::OpenRgbdSequence(d, cam);
    const eval::RgbdExtractResult r = eval::ExtractRgbd(seq, o);
    for (Json rec : r.frames) {
      rec["sequence"] = d;
      lines += rec.dump() + "\n";
    }
    for (const eval::RgbdDetectionFeatures& x : r.features) {
      char head[256];
      std::snprintf(head, sizeof head, ",%.6f,%d,%s,%.4f,%.4f", x.t, x.track,
                    x.truth ? std::to_string(*x.truth).c_str() : "", x.head_height_m, x.speed_m_s);
      csv += d;
      csv += head;
      for (float v : x.hog) {
        char b[24];
        std::snprintf(b, sizeof b, ",%.6g", v);
        csv += b;
      }
      csv += "\n";
    }
    if (model) {
      // Evidence: each detection's P(context); smoothed per track over the trailing window.
      const std::map<int, std::string> truth = f.mapping.empty()
                                                   ? std::map<int, std::string>{}
                                                   : TruthContexts(d, f.mapping, model->labels);
      const int contexts = model->labels.size();
      const int seq_index = static_cast<int>(k);
      // With --back-to-back this sequence starts 1 s after the previous one ended.
      const double offset =
          f.start + (f.back_to_back && !r.features.empty() ? next_start - r.features.front().t : 0);
      if (!r.features.empty()) next_start = offset + r.features.back().t + 1.0;
      std::map<int, TrailingMean> smooth;
      std::map<int, double> last_emit;
      for (const eval::RgbdDetectionFeatures& x : r.features) {
        io::Observation obs;
        obs.t = offset + x.t;
        obs.place = f.place;
        obs.evidence = {io::EvidenceTerm{source, Distribution(x.p.begin(), x.p.end()), {}}};
        if (x.truth && truth.count(*x.truth)) {
          obs.truth = truth.at(*x.truth);
          ++scored;
          correct += model->labels.name(Argmax(x.p)) == *obs.truth;
        }
        frame_records.push_back({obs.t, seq_index, obs});
        auto it = smooth.find(x.track);
        if (it == smooth.end())
          it = smooth.emplace(x.track, TrailingMean(contexts, window_s)).first;
        const Distribution& mean = it->second.Add(x.t, x.p);
        auto le = last_emit.find(x.track);
        if (le == last_emit.end() || every_s == 0 || x.t - le->second >= every_s) {
          obs.evidence[0].dist = mean;
          evidence.push_back({obs.t, seq_index, obs});
          last_emit[x.track] = x.t;
        }
      }
    }
    Json pj = {
        {"sequence", d},
        {"frames_listed", seq.frames.size()},
        {"frames", r.scan.loaded},
        {"skipped", r.scan.skipped},
        {"skipped_reasons", r.scan.skipped_reasons},
        {"rgb_unmatched", seq.rgb_unmatched},
        {"depth_unmatched", seq.depth_unmatched},
        {"tracks", r.tracks},
        {"detect_ms_per_frame", r.scan.loaded > 0 ? 1000 * r.detect_seconds / r.scan.loaded : 0.0}};
    if (r.score) {
      pj["score"] = r.score->ToJson();
      any_score = true;
      pooled.frames += r.score->frames;
      pooled.detections += r.score->detections;
      pooled.truth += r.score->truth;
      pooled.truth_in_range += r.score->truth_in_range;
      pooled.matched += r.score->matched;
      pooled.matched_in_range += r.score->matched_in_range;
    }
    for (const auto& why : r.scan.skipped_reasons) LogWarning("skipped: " + why);
    per.push_back(pj);
    frames += r.scan.loaded;
    skipped += r.scan.skipped;
    detect_s += r.detect_seconds;
    hog_s += r.hog_seconds;
    bar.Update(static_cast<long long>(k + 1));
  }
  bar.Finish();
  AtomicWriteFile(JoinPath(f.common.out, "detections.jsonl"), lines);
  AtomicWriteFile(JoinPath(f.common.out, "features.csv"), csv);
  if (model) {
    WriteSorted(JoinPath(f.common.out, "frames.jsonl"), model->labels, &frame_records);
    WriteSorted(JoinPath(f.common.out, "evidence.jsonl"), model->labels, &evidence);
  }
  Json summary = JsonHeader("rgbd-extract", 1);
  summary["sequences"] = per;
  summary["frames"] = frames;
  summary["skipped"] = skipped;
  summary["detect_ms_per_frame"] = frames > 0 ? 1000 * detect_s / frames : 0.0;
  summary["hog_ms_per_frame"] = frames > 0 ? 1000 * hog_s / frames : 0.0;
  if (model) {
    summary["evidence"] = {{"model", f.model},
                           {"frames_records", frame_records.size()},
                           {"evidence_records", evidence.size()},
                           {"scored", scored},
                           {"accuracy", scored > 0 ? Json(double(correct) / scored) : Json()}};
  }
  if (any_score) summary["score"] = pooled.ToJson();
  WriteJsonFile(JoinPath(f.common.out, "summary.json"), summary);
  std::string md = "# hsm extract rgbd\n\n" + std::to_string(dirs.size()) + " sequence(s), " +
                   std::to_string(frames) + " frames (" + std::to_string(skipped) +
                   " skipped), detection " + Pct(frames > 0 ? 1000 * detect_s / frames : 0) +
                   " ms per frame.\n";
  if (any_score)
    md += "\nAgainst the renderer's masks (box IoU >= " + Pct(o.iou_threshold) + "): precision " +
          Pct(pooled.precision()) + ", recall " + Pct(pooled.recall()) +
          ", recall of the people within the " + Pct(o.detection.depth_cut_m) + " m depth cut " +
          Pct(pooled.recall_in_range()) + " (" + std::to_string(pooled.detections) +
          " detections, " + std::to_string(pooled.truth) + " people, " +
          std::to_string(pooled.truth_in_range) + " in range).\n";
  if (model)
    md += "\nEvidence from `" + f.model + "`: " + std::to_string(frame_records.size()) +
          " per-detection records in frames.jsonl, " + std::to_string(evidence.size()) +
          " smoothed ones in evidence.jsonl (place " + f.place + ")" +
          (scored > 0 ? ", per-detection accuracy " + Pct(double(correct) / scored) + " over " +
                            std::to_string(scored) + " detections with ground truth"
                      : std::string()) +
          ".\n";
  AtomicWriteFile(JoinPath(f.common.out, "summary.md"), md);
  WriteProvenance(f.common.out,
                  {{"inputs", f.inputs},
                   {"skip_bad", f.skip_bad},
                   {"model", f.model},
                   {"place", f.place},
                   {"start", f.start},
                   {"back_to_back", f.back_to_back},
                   {"mapping", f.mapping},
                   {"hog", (model ? model->hog : o.hog).ToJson()},
                   {"window_s", window_s},
                   {"every_s", every_s},
                   {"source", source},
                   {"camera", camera_given ? fallback.ToJson() : Json("per sequence")},
                   {"min_truth_pixels", o.min_truth_pixels},
                   {"iou_threshold", o.iou_threshold}});
  const double secs = SecondsSince(t0);
  char line[256];
  std::snprintf(line, sizeof line, "%lld frames of %zu sequence(s) in %.2f s", frames, dirs.size(),
                secs);
  LogInfo(std::string(line) +
          (any_score
               ? ", precision " + Pct(pooled.precision()) + " recall " + Pct(pooled.recall()) +
                     " (in range " + Pct(pooled.recall_in_range()) + ")"
               : std::string()) +
          " -> " + f.common.out);
}

}  // namespace

void RegisterExtractRgbd(CLI::App* extract) {
  static ExtractRgbdFlags flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      extract, "rgbd",
      "Detect and track people in TUM RGB-D sequences by depth (thesis §4.1.2.2).\n"
      "Each input is a sequence folder (rgb.txt, depth.txt, rgb/, depth/) or a folder holding\n"
      "several (e.g. the output of hsm render). The camera comes from --config camera:, else\n"
      "the sequence's camera.yaml, else Kinect v1 defaults. --config may also hold\n"
      "detection: (depth_cut_m, floor_cut_m, scan_top_m, scan_bottom_m, slice_m,\n"
      "min_slice_points, epsilon_m, neighbour_m, neighbour_px, min_body_points, merge_radius_m,\n"
      "limb_radius_m, limb_max_share, skin_ratio_min, decimate),\n"
      "tracking: (max_speed_m_s, gate_floor_m, max_gap_s, speed_window_s), hog: (window_w,\n"
      "window_h, cell_px, bins, channels, depth_range_m) and extract: (min_truth_pixels,\n"
      "iou_threshold, window_s, every_s, source).\n\n"
      "Writes detections.jsonl (per frame: box, points, head and floor position, track, speed\n"
      "E[|v|] of eq. 2.13; with the renderer's masks the matched person and IoU; with --model\n"
      "P(context) and the context), features.csv (skeleton-free features of every detection:\n"
      "track, head height, speed, HOG), summary.json / summary.md (precision and recall\n"
      "against the masks when present, ms per frame). With --model (of hsm train hog) also two\n"
      "observation logs for hsm map-replay at --place: frames.jsonl (every detection's\n"
      "P(context)) and evidence.jsonl (per track, the mean over the trailing extract.window_s,\n"
      "1 s, every extract.every_s, 1 s), with ground truth from the renderer's activities when\n"
      "--mapping is given. A bad frame stops the run naming it, or with --skip-bad is skipped\n"
      "and counted.\n\n"
      "Example:\n"
      "  hsm render --skeletons $HSM_DATA/skeletons/kard --format kard --people 2 --out r\n"
      "  hsm extract rgbd r --out out/detections\n"
      "  hsm extract rgbd r --model out/hog-kard/model.json --mapping\n"
      "      datasets/kard/office-contexts.yaml --place desk1 --out out/rgbd-evidence");
  AddCommonFlags(c, &f->common, "out/extract-rgbd", kConfigFlag);
  c->add_option("inputs", f->inputs, "sequence folders")->required();
  c->add_flag("--skip-bad", f->skip_bad, "skip and count bad frames instead of stopping");
  c->add_option("--model", f->model, "HOG model of hsm train hog: write context evidence")
      ->check(CLI::ExistingFile);
  c->add_option("--place", f->place, "the evidence records' place")->capture_default_str();
  c->add_option("--start", f->start, "seconds added to the frames' times in the evidence")
      ->capture_default_str();
  c->add_flag("--back-to-back", f->back_to_back,
              "lay the sequences' evidence end to end in time (1 s apart) instead of at their "
              "own times (rendered views all start at 0)");
  c->add_option("--mapping", f->mapping,
                "activity -> context mapping: ground truth of the evidence from the renderer's "
                "skeleton.jsonl")
      ->check(CLI::ExistingFile);
  c->callback([f] { RunExtractRgbd(*f); });
}

}  // namespace hsm::app
