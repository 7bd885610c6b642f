#include "hsm/pipeline/train_hog.h"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <set>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/eval/hog_eval.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/io/timeline.h"
#include "hsm/learn/parallel.h"
#include "hsm/pipeline/skeleton_config.h"
#include "hsm/viz/render.h"

namespace hsm::pipeline {

void HogDataOptions::Check() const {
  detection.Check();
  hog.Check();
  skeleton.Check();
  HSM_CHECK(segments >= 1 && segments <= 72, ConfigError, "hog.segments must be in 1..72, got ",
            segments);
  HSM_CHECK(frame_stride >= 1, ConfigError, "hog.frame_stride must be >= 1, got ", frame_stride);
  HSM_CHECK(std::isfinite(min_iou) && min_iou > 0 && min_iou <= 1, ConfigError,
            "hog.min_iou must be in (0, 1], got ", min_iou);
}

namespace {

// skeleton.jsonl of a view: per rgb timestamp (%.6f), person 1's joints in camera metres.
std::map<std::string, geometry::Skeleton> ReadViewSkeletons(const std::string& dir) {
  const std::string path = JoinPath(dir, "skeleton.jsonl");
  std::ifstream in(path);
  HSM_CHECK(in, IoError, path, ": cannot open (hsm render writes it beside each view)");
  std::map<std::string, geometry::Skeleton> out;
  std::string line;
  long n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    try {
      const Json j = Json::parse(line);
      char stamp[64];
      std::snprintf(stamp, sizeof stamp, "%.6f", j.at("t").get<double>());
      for (const Json& p : j.at("people")) {
        if (p.at("id").get<int>() != 1) continue;
        const Json& c = p.at("camera_m");
        HSM_CHECK(c.size() == geometry::kJointCount, DataError, path, ":", n, ": ", c.size(),
                  " joints, expected ", geometry::kJointCount);
        geometry::Skeleton s;
        for (int k = 0; k < geometry::kJointCount; ++k)
          s.position_mm[k] = 1000.0 * Eigen::Vector3d(c[k][0].get<double>(), c[k][1].get<double>(),
                                                      c[k][2].get<double>());
        out[stamp] = s;
      }
    } catch (const Json::exception& e) {
      throw DataError(internal::Concat(path, ":", n, ": ", e.what()));
    }
  }
  return out;
}

// The camera's "up" (world +z) in the camera frame, from render.json's world_from_camera.
Eigen::Vector3d UpInCamera(const Json& m, const std::string& where) {
  HSM_CHECK(m.is_array() && m.size() == 4, DataError, where,
            ": world_from_camera must be a 4 x 4 matrix");
  Eigen::Matrix3d r;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r(a, b) = m[a][b].get<double>();
  return (r.transpose() * Eigen::Vector3d::UnitZ()).normalized();
}

}  // namespace

learn::HogData LoadHogData(const std::string& render_dir, const std::string& mapping_path,
                           const HogDataOptions& o, const std::function<void(int, int)>& progress) {
  o.Check();
  const std::string index_path = JoinPath(render_dir, "render.json");
  const Json index = ReadJsonFile(index_path);
  HSM_CHECK(index.value("format", "") == "hsm.render", DataError, index_path,
            ": not an hsm render index (format hsm.render)");
  // The mapping over the activities of the rendered sequences.
  std::vector<std::string> activities;
  for (const Json& s : index.at("sequences")) {
    const std::string a = s.value("activity", "");
    if (!a.empty() && std::find(activities.begin(), activities.end(), a) == activities.end())
      activities.push_back(a);
  }
  HSM_CHECK(!activities.empty(), DataError, index_path,
            ": no rendered sequence has an activity label");
  const io::LabelMapping mapping = io::LoadLabelMapping(mapping_path, activities, true);
  learn::HogData d;
  d.labels = mapping.to;
  d.hog = o.hog;
  d.segments = o.segments;
  const int k = d.labels.size();
  auto context_of = [&](const std::string& a) {
    const auto it = std::find(activities.begin(), activities.end(), a);
    return it == activities.end() ? -1 : mapping.index[it - activities.begin()];
  };
  struct Pending {
    learn::HogView view;
    Eigen::Vector3d up;
  };
  std::vector<Pending> pending;
  long excluded_views = 0;
  for (const Json& s : index.at("sequences")) {
    const std::string activity = s.value("activity", "");
    if (activity.empty() || context_of(activity) < 0) {
      excluded_views += static_cast<long>(s.at("views").size());
      continue;
    }
    for (const Json& v : s.at("views")) {
      learn::HogView hv{JoinPath(render_dir, v.at("dir").get<std::string>()), s.at("id"),
                        s.value("person", ""), activity, v.at("angle_deg").get<double>()};
      pending.push_back({hv, UpInCamera(v.at("world_from_camera"), hv.dir)});
    }
  }
  HSM_CHECK(!pending.empty(), DataError, index_path, ": no view of a sequence that ", mapping_path,
            " maps to a context");
  const perception::HogExtractor hog(o.hog);
  // Each view on its own (in parallel), merged in view order: the same data for any thread count.
  struct ViewOut {
    std::vector<learn::HogSample> samples;
    std::vector<long> frame;
    std::vector<double> t;
    std::vector<perception::SkeletonFeatures> skeleton;
    long frames = 0, missed = 0, invalid = 0, bad = 0;
    std::vector<std::string> bad_reasons;
  };
  std::vector<ViewOut> outs(pending.size());
  std::mutex mu;
  int finished = 0;
  if (progress) progress(0, static_cast<int>(pending.size()));
  learn::ParallelFor(static_cast<int>(pending.size()), o.threads, [&](int vi) {
    const learn::HogView& hv = pending[vi].view;
    ViewOut& out = outs[vi];
    const int context = context_of(hv.activity);
    const int segment = perception::ViewSegment(hv.angle_deg, o.segments);
    const io::RgbdSequence seq = io::OpenRgbdSequence(hv.dir, io::CameraConfigOfSequence(hv.dir));
    const std::map<std::string, geometry::Skeleton> skeletons = ReadViewSkeletons(hv.dir);
    // Frames kept: their HOG sample and their skeleton (for the view's skeleton sequence).
    std::vector<learn::HogSample> kept;
    geometry::SkeletonSequence skel;
    skel.up_hint = pending[vi].up;
    std::vector<int> skel_index;  // per kept sample: its frame in skel
    for (size_t i = 0; i < seq.frames.size(); i += o.frame_stride) {
      ++out.frames;
      io::RgbdImages img;
      try {
        img = io::LoadRgbdFrame(seq, i);
      } catch (const DataError& e) {
        if (!o.skip_bad) throw;
        ++out.bad;
        out.bad_reasons.push_back(e.what());
        continue;
      }
      char stamp[64];
      std::snprintf(stamp, sizeof stamp, "%.6f", seq.frames[i].t_rgb);
      const auto sk = skeletons.find(stamp);
      HSM_CHECK(sk != skeletons.end(), DataError, hv.dir, ": frame ", stamp,
                " has no person 1 in skeleton.jsonl");
      skel.frames.push_back(sk->second);
      skel.time_s.push_back(seq.frames[i].t_rgb);
      skel.frame_number.push_back(static_cast<long>(i));
      const std::optional<cv::Mat> mask = io::LoadRenderMask(seq, i, img.depth_m.size());
      HSM_CHECK(mask.has_value(), DataError, hv.dir, ": frame ", stamp,
                " has no mask (the HOG data comes from hsm render's output)");
      const cv::Rect truth = cv::boundingRect(*mask == 1);
      const std::vector<perception::HumanDetection> det =
          perception::DetectHumans(img.depth_m, img.rgb, seq.camera, o.detection);
      int best = -1;
      double best_iou = o.min_iou;
      for (size_t j = 0; j < det.size(); ++j) {
        const double iou = perception::BoxIou(det[j].box, truth);
        if (iou >= best_iou) best = static_cast<int>(j), best_iou = iou;
      }
      if (best < 0) {
        ++out.missed;
        continue;
      }
      learn::HogSample s;
      s.frame = static_cast<long>(i);
      s.t = seq.frames[i].t_rgb;
      s.context = context;
      s.segment = segment;
      hog.Compute(img.depth_m, img.rgb, det[best], &s.hog);
      kept.push_back(std::move(s));
      skel_index.push_back(static_cast<int>(skel.frames.size()) - 1);
    }
    if (!kept.empty()) {
      const std::vector<perception::SkeletonFeatures> sf =
          perception::SequenceFeatures(skel, pending[vi].up, o.skeleton);
      for (size_t j = 0; j < kept.size(); ++j) {
        const perception::SkeletonFeatures& f = sf[skel_index[j]];
        if (!f.valid) {
          ++out.invalid;
          continue;
        }
        out.frame.push_back(kept[j].frame);
        out.t.push_back(kept[j].t);
        out.skeleton.push_back(f);
        out.samples.push_back(std::move(kept[j]));
      }
    }
    std::lock_guard<std::mutex> lock(mu);
    ++finished;
    if (progress) progress(finished, static_cast<int>(pending.size()));
  });
  long frames = 0, missed = 0, invalid = 0, bad = 0;
  std::vector<long> per_class(k, 0);
  std::vector<std::string> bad_reasons;
  for (size_t vi = 0; vi < pending.size(); ++vi) {
    ViewOut& out = outs[vi];
    frames += out.frames;
    missed += out.missed;
    invalid += out.invalid;
    bad += out.bad;
    bad_reasons.insert(bad_reasons.end(), out.bad_reasons.begin(), out.bad_reasons.end());
    if (out.samples.empty()) continue;
    const learn::HogView& hv = pending[vi].view;
    for (learn::HogSample& s : out.samples) {
      s.view = static_cast<int>(d.views.size());
      ++per_class[s.context];
      d.samples.push_back(std::move(s));
    }
    d.skeleton.Add({hv.sequence + "/" + std::to_string(vi), hv.person, hv.activity}, out.frame,
                   out.t, out.skeleton);
    d.views.push_back(hv);
  }
  HSM_CHECK(!d.samples.empty(), DataError, render_dir, ": no frame with a detected person (",
            frames, " frames, ", missed, " without a matching detection)");
  Json pc = Json::object();
  for (int c = 0; c < k; ++c) pc[d.labels.name(c)] = per_class[c];
  Json reasons = Json::array();
  for (size_t i = 0; i < bad_reasons.size() && i < 20; ++i) reasons.push_back(bad_reasons[i]);
  d.counts = {{"views", d.views.size()},
              {"views_excluded_by_mapping", excluded_views},
              {"frames", frames},
              {"samples", d.samples.size()},
              {"missed_detections", missed},
              {"invalid_skeletons", invalid},
              {"bad_frames", bad},
              {"bad_frame_reasons", reasons},
              {"per_class", pc}};
  return d;
}

void RunTrainHog(const TrainHogOptions& f) {
  SetQuiet(f.run.quiet);
  const auto start = std::chrono::steady_clock::now();
  Config cfg = LoadConfig(f.run);
  HogDataOptions data;
  perception::ReadHumanDetectionOptions(cfg.Child("detection"), &data.detection);
  const Config hc = cfg.Child("hog");
  perception::ReadHogOptions(hc, &data.hog);
  hc.Get("segments", &data.segments);
  hc.Get("frame_stride", &data.frame_stride);
  hc.Get("min_iou", &data.min_iou);
  eval::HogProtocolOptions po;
  hc.Get("c", &po.svm.c);
  hc.Get("eps", &po.svm.eps);
  hc.Get("bias", &po.svm.bias);
  hc.Get("solver", &po.svm.solver);
  hc.Get("calibration_folds", &po.calibration_folds);
  const SkeletonConfig sc = ReadSkeletonConfig(cfg);
  cfg.Finish();
  data.skeleton = sc.features;
  if (!f.channels.empty()) data.hog.channels = f.channels;
  if (f.c > 0) po.svm.c = f.c;
  if (f.frame_stride > 0) data.frame_stride = f.frame_stride;
  data.skip_bad = f.skip_bad;
  data.threads = f.run.threads;
  CheckAsUsage([&] {
    data.Check();
    po.svm.Check();
    HSM_CHECK(po.calibration_folds == 0 || po.calibration_folds >= 2, ConfigError,
              "hog.calibration_folds must be 0 or >= 2, got ", po.calibration_folds);
  });
  po.skeleton = sc.train;
  po.r_split_mm = sc.features.r_split_mm;
  po.with_skeleton = !f.no_skeleton;
  po.seed = f.run.seed;
  po.threads = f.run.threads;
  po.smooth_window_s = sc.classify.window_s;
  HSM_CHECK(!f.renders.empty(), UsageError, "give a render folder");
  HSM_CHECK(f.mappings.size() == 1 || f.mappings.size() == f.renders.size(), UsageError,
            "give one --mapping for every render folder, or one for all (", f.renders.size(),
            " folders, ", f.mappings.size(), " mappings)");
  const bool several = f.renders.size() > 1;
  const std::vector<std::string> protocols = ParseProtocols(f.protocol, several);

  const auto t_read = std::chrono::steady_clock::now();
  std::vector<std::pair<std::string, learn::HogData>> sets;
  for (size_t i = 0; i < f.renders.size(); ++i) {
    const NamedPath np = several ? ParseNamedPath(f.renders[i], true) : NamedPath{"", f.renders[i]};
    HSM_CHECK(FileExists(JoinPath(np.path, "render.json")), UsageError, np.path,
              ": not the output of hsm render (no render.json)");
    std::optional<Progress> load_bar;
    sets.emplace_back(np.name, LoadHogData(np.path, f.mappings[f.mappings.size() == 1 ? 0 : i],
                                           data, [&](int done, int total) {
                                             if (!load_bar)
                                               load_bar.emplace("hog features " + np.name,
                                                                f.run.quiet ? 0 : total);
                                             load_bar->Update(done);
                                           }));
    if (load_bar) load_bar->Finish();
  }
  eval::CombinedHogSets combined;  // several sets as one (lodo), else the one set
  if (several)
    combined = eval::CombineHogSets(std::move(sets));
  else
    combined.data = std::move(sets.front().second);
  const learn::HogData& d = combined.data;
  const std::vector<std::string>& dataset = combined.dataset;
  const std::string renders_text = Joined(f.renders), mappings_text = Joined(f.mappings);
  const double read_s = SecondsSince(t_read);
  LogInfo(internal::Concat(d.samples.size(), " frames with features from ", d.views.size(),
                           " views (", d.counts["missed_detections"].get<long>(),
                           " frames without a matching detection, ",
                           d.counts["invalid_skeletons"].get<long>(), " invalid skeletons), ",
                           d.hog.Dim(), " HOG values each, in ", read_s, " s"));
  int classes = 0;
  for (const auto& [name, n] : d.counts["per_class"].items()) classes += n.get<long>() > 0;
  HSM_CHECK(classes >= 2, DataError, renders_text, ": the frames show ", classes,
            " context(s); a classifier needs at least 2 (render more sequences, e.g. "
            "hsm render --max-sequences 0 --mapping ...)");
  for (const Json& why : d.counts["bad_frame_reasons"])
    LogWarning("skipped: " + why.get<std::string>());
  MakeDirs(f.run.out);
  // The skeleton side's features, as hsm extract skeleton writes them (hsm train skeleton reads
  // it).
  perception::WriteFeatureTable(JoinPath(f.run.out, "skeleton-features.csv"), d.skeleton);
  const std::string title = f.title.empty() ? renders_text : f.title;
  Json report = JsonHeader("hog-report", 1);
  report["render"] = several ? Json(f.renders) : Json(f.renders.front());
  report["mapping"] = f.mappings.size() > 1 ? Json(f.mappings) : Json(f.mappings.front());
  report["labels"] = d.labels.names();
  report["counts"] = d.counts;
  report["hog"] = d.hog.ToJson();
  report["segments"] = d.segments;
  report["svm"] = po.svm.ToJson();
  report["seed"] = f.run.seed;
  Json timing = {{"features_s", read_s},
                 {"features_ms_per_frame",
                  1000 * read_s / std::max<double>(1, d.counts["frames"].get<double>())}};
  std::string md = "# HOG context classifier: " + title + "\n\n";
  md += "Rendered data `" + renders_text + "`, contexts from `" + mappings_text + "`; HOG on " +
        d.hog.channels + " (window " + std::to_string(d.hog.window_w) + " x " +
        std::to_string(d.hog.window_h) + ", cells " + std::to_string(d.hog.cell_px) + " px, " +
        std::to_string(d.hog.bins) + " bins: " + std::to_string(d.hog.Dim()) + " values), " +
        std::to_string(d.segments) + " view segments x " + std::to_string(d.labels.size()) +
        " contexts as subclasses, linear SVM C " + internal::Concat(po.svm.c) + ", seed " +
        std::to_string(f.run.seed) + ".\n\n";
  md +=
      "Systems: `hog` (the thesis: one linear SVM class per view segment and context, mapped "
      "back to the context), `hog-flat` (one class per context, no view subclasses)" +
      std::string(po.with_skeleton ? ", and the skeleton classifier (`posture`, `joint`, as "
                                     "`hsm train skeleton`) on the renderer's ground-truth "
                                     "skeletons of the same frames, on the same folds"
                                   : "") +
      ".\n\nFrames: " + d.counts.dump() + "\n\n";
  RunAndReportProtocols(
      protocols,
      [&](const std::string& p, const std::function<void(int, int)>& fold_progress) {
        return eval::RunHogProtocol(d, p, po, fold_progress, dataset);
      },
      d.labels, title, f.run.out, &report, &timing, &md);

  const auto t_train = std::chrono::steady_clock::now();
  const learn::HogModel model =
      learn::HogModel::Train(d, {}, true, po.svm, po.calibration_folds, f.run.seed);
  timing["final_model_s"] = SecondsSince(t_train);
  const std::string model_path = JoinPath(f.run.out, "model.json");
  WriteJsonFile(model_path, model.ToJson(), false);
  md += "## Final model\n\n`model.json`: trained on all " + std::to_string(d.samples.size()) +
        " frames, " + std::to_string(model.svm.subclasses().size()) +
        " subclasses present, softmax temperature " + internal::Concat(model.svm.temperature()) +
        ". Use it with `hsm extract rgbd --model`.\n";
  WriteTrainingReport(f.run.out, report, md, &timing,
                      {{"render", f.renders},
                       {"mapping", f.mappings},
                       {"hog", d.hog.ToJson()},
                       {"segments", d.segments},
                       {"frame_stride", data.frame_stride},
                       {"min_iou", data.min_iou},
                       {"svm", po.svm.ToJson()},
                       {"protocol", f.protocol},
                       {"seed", f.run.seed}},
                      model_path, start);
}

}  // namespace hsm::pipeline