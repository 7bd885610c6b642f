#include "hsm/pipeline/extract_rgbd.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <set>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/io/observation_log.h"
#include "hsm/io/timeline.h"

namespace hsm::pipeline {

void RgbdSequenceOptions::Check() const {
  detection.Check();
  tracking.Check();
  HSM_CHECK(min_truth_pixels >= 1, ConfigError, "extract.min_truth_pixels must be >= 1, got ",
            min_truth_pixels);
  HSM_CHECK(std::isfinite(iou_threshold) && iou_threshold > 0 && iou_threshold <= 1, ConfigError,
            "extract.iou_threshold must be in (0, 1], got ", iou_threshold);
}

RgbdSequenceResult ExtractRgbdSequence(const io::RgbdSequence& seq, const RgbdSequenceOptions& o) {
  o.Check();
  RgbdSequenceResult r;
  const perception::HogExtractor hog(o.model ? o.model->hog : o.hog);
  perception::HumanTracker tracker(o.tracking);
  std::set<int> tracks;
  bool any_truth = false;
  eval::DetectionScore score;
  r.scan = io::ForEachRgbdFrame(seq, o.skip_bad, [&](size_t i, const io::RgbdImages& img) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<perception::HumanDetection> det =
        perception::DetectHumans(img.depth_m, img.rgb, seq.camera, o.detection);
    r.detect_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double t = seq.frames[i].t_rgb;
    const std::vector<perception::TrackedHuman> tr = tracker.Update(t, det);
    // The renderer's person ids of the frame, if the sequence has masks.
    std::optional<std::vector<eval::TruthPerson>> truth;
    if (const std::optional<cv::Mat> mask = io::LoadRenderMask(seq, i, img.depth_m.size()))
      truth = eval::TruthFromMask(*mask, img.depth_m, o.detection.depth_cut_m, o.min_truth_pixels);
    std::vector<int> match(det.size(), -1);
    std::vector<double> iou_of(det.size(), 0);
    if (truth) {
      any_truth = true;
      std::vector<cv::Rect> boxes;
      for (const auto& d : det) boxes.push_back(d.box);
      const eval::DetectionMatch m = eval::MatchDetections(boxes, *truth, o.iou_threshold);
      match = m.truth_of;
      iou_of = m.iou;
      score.AddFrame(det.size(), *truth, m);
    }
    Json people = Json::array();
    const auto t1 = std::chrono::steady_clock::now();
    for (size_t d = 0; d < det.size(); ++d) {
      RgbdDetectionFeatures f;
      f.t = t;
      f.track = tr[d].track;
      f.head_height_m = det[d].head_height_m;
      f.speed_m_s = tr[d].speed_m_s;
      if (truth && match[d] >= 0) f.truth = (*truth)[match[d]].id;
      hog.Compute(img.depth_m, img.rgb, det[d], &f.hog);
      if (o.model) {
        f.p.resize(o.model->labels.size());
        o.model->Probabilities(f.hog, f.p);
      }
      r.features.push_back(std::move(f));
    }
    r.hog_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    for (size_t d = 0; d < det.size(); ++d) {
      const auto& x = det[d];
      tracks.insert(tr[d].track);
      Json p = {{"track", tr[d].track},
                {"box", {x.box.x, x.box.y, x.box.width, x.box.height}},
                {"points", x.points},
                {"head", {x.head.x(), x.head.y(), x.head.z()}},
                {"head_height_m", x.head_height_m},
                {"floor", {x.floor_xy.x(), x.floor_xy.y()}},
                {"reach_m", x.reach_m},
                {"width_m", x.width_m},
                {"speed_m_s", tr[d].speed_m_s}};
      if (x.skin_ratio >= 0) p["skin_ratio"] = x.skin_ratio;
      const RgbdDetectionFeatures& f = r.features[r.features.size() - det.size() + d];
      if (!f.p.empty()) {
        p["p"] = f.p;
        p["context"] = o.model->labels.name(Argmax(f.p));
      }
      if (truth) {
        p["truth"] = match[d] >= 0 ? Json((*truth)[match[d]].id) : Json(nullptr);
        p["iou"] = iou_of[d];
      }
      people.push_back(p);
    }
    r.frames.push_back(
        {{"t", t}, {"frame", i}, {"people", people}, {"mean_speed_m_s", tracker.MeanSpeed()}});
  });
  if (any_truth) r.score = score;
  r.tracks = static_cast<int>(tracks.size());
  return r;
}

namespace {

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

}  // namespace

void RunExtractRgbd(const ExtractRgbdOptions& f) {
  SetQuiet(f.run.quiet);
  Config cfg = LoadConfig(f.run);
  io::CameraConfig fallback;
  io::ReadCameraConfig(cfg.Child("camera"), &fallback);
  const bool camera_given = cfg.Has("camera");
  RgbdSequenceOptions o;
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
  std::optional<learn::HogModel> model;
  if (!f.model.empty()) {
    model = learn::HogModel::FromJsonFile(f.model);
    o.model = &*model;
  }
  o.skip_bad = f.skip_bad;
  o.Check();
  HSM_CHECK(!f.inputs.empty() || !f.bag.empty(), UsageError,
            "no input: give sequence folders, or --bag with --depth-topic and --rgb-topic");
  HSM_CHECK(f.bag.empty() || (!f.topics.depth.empty() && !f.topics.rgb.empty()), UsageError,
            "--bag needs --depth-topic and --rgb-topic (sensor_msgs/Image topics of the bag)");
  HSM_CHECK(!f.bag.empty() ||
                (f.topics.depth.empty() && f.topics.rgb.empty() && f.topics.camera_info.empty()),
            UsageError, "--depth-topic, --rgb-topic and --camera-info-topic need --bag");
  // The sequences: the folders', then the bag (its path is its name in the outputs).
  std::vector<std::string> dirs;
  for (const auto& in : f.inputs)
    for (const auto& d : SequenceDirs(in)) dirs.push_back(d);
  if (!f.bag.empty()) dirs.push_back(f.bag);

  MakeDirs(f.run.out);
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
  Progress bar("extract rgbd", f.run.quiet ? 0 : static_cast<long long>(dirs.size()));
  for (size_t k = 0; k < dirs.size(); ++k) {
    const std::string& d = dirs[k];
    const bool is_bag = !f.bag.empty() && k + 1 == dirs.size();
    // The camera: --config's camera: section, else the sequence's camera.yaml, else defaults (a
    // bag: its camera info's intrinsics, the rest from --config or the defaults).
    const io::RgbdSequence seq =
        is_bag ? io::OpenRgbdBag(d, f.topics, fallback)
               : io::OpenRgbdSequence(
                     d, camera_given ? fallback : io::CameraConfigOfSequence(d, fallback));
    for (const std::string& w : seq.warnings) LogWarning(w);
    const RgbdSequenceResult r = ExtractRgbdSequence(seq, o);
    for (Json rec : r.frames) {
      rec["sequence"] = d;
      lines += rec.dump() + "\n";
    }
    for (const RgbdDetectionFeatures& x : r.features) {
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
      const std::map<int, std::string> truth = f.mapping.empty() || is_bag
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
      for (const RgbdDetectionFeatures& x : r.features) {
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
    if (is_bag) {
      pj["camera"] = seq.camera.ToJson();  // the intrinsics as taken from the bag (or config)
      pj["warnings"] = seq.warnings;
    }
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
  AtomicWriteFile(JoinPath(f.run.out, "detections.jsonl"), lines);
  AtomicWriteFile(JoinPath(f.run.out, "features.csv"), csv);
  if (model) {
    WriteSorted(JoinPath(f.run.out, "frames.jsonl"), model->labels, &frame_records);
    WriteSorted(JoinPath(f.run.out, "evidence.jsonl"), model->labels, &evidence);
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
  WriteJsonFile(JoinPath(f.run.out, "summary.json"), summary);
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
  AtomicWriteFile(JoinPath(f.run.out, "summary.md"), md);
  WriteProvenance(f.run.out, {{"inputs", f.inputs},
                              {"bag", f.bag},
                              {"depth_topic", f.topics.depth},
                              {"rgb_topic", f.topics.rgb},
                              {"camera_info_topic", f.topics.camera_info},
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
          " -> " + f.run.out);
}

}  // namespace hsm::pipeline
