#include "hsm/eval/hog_eval.h"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <set>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/eval/rgbd_extract.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/io/timeline.h"
#include "hsm/learn/cross_validation.h"
#include "hsm/learn/parallel.h"

namespace hsm::eval {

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

HogData LoadHogData(const std::string& render_dir, const std::string& mapping_path,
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
  HogData d;
  d.labels = mapping.to;
  d.hog = o.hog;
  d.segments = o.segments;
  const int k = d.labels.size();
  auto context_of = [&](const std::string& a) {
    const auto it = std::find(activities.begin(), activities.end(), a);
    return it == activities.end() ? -1 : mapping.index[it - activities.begin()];
  };
  struct Pending {
    HogView view;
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
      HogView hv{JoinPath(render_dir, v.at("dir").get<std::string>()), s.at("id"),
                 s.value("person", ""), activity, v.at("angle_deg").get<double>()};
      pending.push_back({hv, UpInCamera(v.at("world_from_camera"), hv.dir)});
    }
  }
  HSM_CHECK(!pending.empty(), DataError, index_path, ": no view of a sequence that ", mapping_path,
            " maps to a context");
  const perception::HogExtractor hog(o.hog);
  // Each view on its own (in parallel), merged in view order: the same data for any thread count.
  struct ViewOut {
    std::vector<HogSample> samples;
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
    const HogView& hv = pending[vi].view;
    ViewOut& out = outs[vi];
    const int context = context_of(hv.activity);
    const int segment = perception::ViewSegment(hv.angle_deg, o.segments);
    const io::RgbdSequence seq = io::OpenRgbdSequence(hv.dir, io::CameraConfigOfSequence(hv.dir));
    const std::map<std::string, geometry::Skeleton> skeletons = ReadViewSkeletons(hv.dir);
    // Frames kept: their HOG sample and their skeleton (for the view's skeleton sequence).
    std::vector<HogSample> kept;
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
      const std::optional<cv::Mat> mask = LoadRenderMask(seq, i, img.depth_m.size());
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
      HogSample s;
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
    const HogView& hv = pending[vi].view;
    for (HogSample& s : out.samples) {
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

HogModel HogModel::Train(const HogData& d, std::span<const int> rows, bool subclasses,
                         const learn::LinearSvmOptions& o, int calibration_folds, uint64_t seed) {
  HogModel m;
  m.labels = d.labels;
  m.subclasses = subclasses;
  m.hog = d.hog;
  const int k = d.labels.size();
  std::vector<int> all;
  if (rows.empty()) {
    all.resize(d.samples.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    rows = all;
  }
  const int segments = subclasses ? d.segments : 1;
  m.segments = segments;
  std::vector<int> class_of(static_cast<size_t>(segments) * k);
  for (size_t s = 0; s < class_of.size(); ++s) class_of[s] = static_cast<int>(s) % k;
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  x.reserve(rows.size());
  y.reserve(rows.size());
  for (int r : rows) {
    const HogSample& s = d.samples[r];
    x.push_back(s.hog);
    y.push_back(subclasses ? Subclass(s, k) : s.context);
  }
  const bool calibrate = calibration_folds >= 2 && rows.size() >= 2;
  m.svm = learn::LinearSvm::Train(x, y, class_of, k, o, !calibrate);
  if (calibrate) {
    // Held-out class scores for the temperature.
    std::vector<int> ctx;
    std::vector<std::string> who;
    for (int r : rows) {
      ctx.push_back(d.samples[r].context);
      who.push_back(d.views[d.samples[r].view].person);
    }
    std::vector<std::vector<double>> scores;
    std::vector<int> truth;
    for (const learn::Fold& f : learn::InnerFolds(ctx, who, calibration_folds, seed)) {
      std::vector<std::vector<float>> xt;
      std::vector<int> yt;
      for (int i : f.train) {
        xt.push_back(x[i]);
        yt.push_back(y[i]);
      }
      const learn::LinearSvm inner = learn::LinearSvm::Train(xt, yt, class_of, k, o, false);
      for (int i : f.test) {
        scores.push_back(inner.ClassScores(x[i]));
        truth.push_back(ctx[i]);
      }
    }
    m.svm.Calibrate(scores, truth);
  }
  return m;
}

void HogModel::Probabilities(std::span<const float> hog_features, std::span<double> out) const {
  svm.Probabilities(hog_features, out);
}

Json HogModel::ToJson() const {
  return {{"format", "hsm.hog-model"}, {"version", 1},
          {"labels", labels.names()},  {"segments", segments},
          {"subclasses", subclasses},  {"hog", hog.ToJson()},
          {"svm", svm.ToJson()}};
}

HogModel HogModel::FromJson(const Json& j) {
  HogModel m;
  try {
    HSM_CHECK(j.at("format") == "hsm.hog-model" && j.at("version") == 1, DataError,
              "not an hsm.hog-model version 1 file");
    m.labels = LabelSet(j.at("labels").get<std::vector<std::string>>());
    m.segments = j.at("segments").get<int>();
    m.subclasses = j.at("subclasses").get<bool>();
    m.hog = perception::HogOptions::FromJson(j.at("hog"));
    m.svm = learn::LinearSvm::FromJson(j.at("svm"));
  } catch (const Json::exception& e) {
    throw DataError(std::string("HOG model: ").append(e.what()));
  }
  HSM_CHECK(m.svm.classes() == m.labels.size(), DataError, "HOG model: ", m.svm.classes(),
            " classes but ", m.labels.size(), " labels");
  HSM_CHECK(m.svm.dim() == perception::HogExtractor(m.hog).dim(), DataError,
            "HOG model: ", m.svm.dim(), " weights per subclass, its HOG options give ",
            perception::HogExtractor(m.hog).dim(), " features");
  return m;
}

HogModel HogModel::FromJsonFile(const std::string& path) {
  try {
    return FromJson(ReadJsonFile(path));
  } catch (const DataError& e) {
    throw DataError(path + ": " + e.what());
  }
}

ProtocolResult RunHogProtocol(const HogData& d, const std::string& protocol,
                              const HogProtocolOptions& o,
                              const std::function<void(int, int)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  const int k = d.labels.size();
  // The skeleton systems first: they fix the folds (same frames, same seed, same order), and
  // their report layout is the one the HOG systems join.
  SkeletonLabelling lab;
  lab.labels = d.labels;
  for (size_t i = 0; i < d.samples.size(); ++i) {
    lab.frames.rows.push_back(static_cast<int>(i));
    lab.frames.y.push_back(d.samples[i].context);
    lab.frames.person.push_back(d.views[d.samples[i].view].person);
  }
  ProtocolResult r;
  std::vector<learn::Fold> folds;
  if (protocol == "lopo") {
    const std::set<std::string> persons(lab.frames.person.begin(), lab.frames.person.end());
    HSM_CHECK(persons.size() >= 2, DataError,
              "leave-one-person-out needs frames of at least 2 persons (found ", persons.size(),
              ")");
    folds = learn::LeaveOneGroupOut(lab.frames.person);
  } else if (protocol == "lfo") {
    folds = learn::LeaveFramesOut(static_cast<int>(d.samples.size()), o.skeleton.lfo_test_fraction,
                                  o.skeleton.lfo_repeats, o.seed, lab.frames.y);
  } else {
    throw UsageError("unknown protocol '" + protocol + "' (expected lopo or lfo)");
  }
  const int nf = static_cast<int>(folds.size());
  const int steps = nf * (o.with_skeleton ? 2 : 1);
  int done = 0;
  if (progress) progress(0, steps);
  if (o.with_skeleton) {
    r = RunSkeletonProtocol(d.skeleton, lab, protocol, o.skeleton, o.r_split_mm, o.seed, o.threads,
                            o.smooth_window_s, [&](int f, int) {
                              if (progress) progress(f, steps);
                            });
    done = nf;
    HSM_CHECK(static_cast<int>(r.folds.size()) == nf, DataError, "the skeleton protocol made ",
              r.folds.size(), " folds, the HOG one ", nf);
  } else {
    r.protocol = protocol;
    for (const learn::Fold& f : folds) r.folds.push_back({{"name", f.name}});
  }
  // The HOG systems, the folds in parallel.
  const std::vector<std::pair<std::string, bool>> systems = {{"hog", true}, {"hog-flat", false}};
  struct FoldOut {
    std::vector<learn::ConfusionMatrix> cm, sit, stand, smooth;
    std::vector<std::map<std::string, learn::ConfusionMatrix>> person;
    std::vector<Json> info;
    bool skipped = false;
  };
  std::vector<FoldOut> outs(nf);
  std::mutex mu;
  int finished = 0;
  learn::ParallelFor(nf, o.threads, [&](int f) {
    const learn::Fold& fold = folds[f];
    FoldOut& out = outs[f];
    std::set<int> train_classes;
    for (int i : fold.train) train_classes.insert(d.samples[i].context);
    if (train_classes.size() < 2) {
      out.skipped = true;
    } else {
      for (const auto& [name, sub] : systems) {
        const HogModel m = HogModel::Train(d, fold.train, sub, o.svm, o.calibration_folds, o.seed);
        learn::ConfusionMatrix cm(k), sit(k), stand(k), smooth_cm(k);
        std::map<std::string, learn::ConfusionMatrix> person;
        TrailingMean smooth(k, o.smooth_window_s);
        int last_view = -1;
        std::vector<double> p(k);
        for (int i : fold.test) {
          const HogSample& s = d.samples[i];
          m.Probabilities(s.hog, p);
          const int pred = Argmax(p);
          cm.Add(s.context, pred);
          if (s.view != last_view) {
            smooth.Reset();
            last_view = s.view;
          }
          smooth_cm.Add(s.context, Argmax(smooth.Add(s.t, p)));
          const bool sitting = d.skeleton.rows[i].features.posture == perception::Posture::kSitting;
          (sitting ? sit : stand).Add(s.context, pred);
          const std::string& who = d.views[s.view].person;
          auto it = person.find(who);
          if (it == person.end()) it = person.emplace(who, learn::ConfusionMatrix(k)).first;
          it->second.Add(s.context, pred);
        }
        out.cm.push_back(cm);
        out.sit.push_back(sit);
        out.stand.push_back(stand);
        out.smooth.push_back(smooth_cm);
        out.person.push_back(person);
        out.info.push_back({{"accuracy", cm.accuracy()},
                            {"smoothed_accuracy", smooth_cm.accuracy()},
                            {"macro_f1", cm.macro_f1()},
                            {"subclasses", m.svm.subclasses().size()},
                            {"temperature", m.svm.temperature()}});
      }
    }
    std::lock_guard<std::mutex> lock(mu);
    ++finished;
    if (progress) progress(done + finished, steps);
  });
  for (size_t si = 0; si < systems.size(); ++si) {
    SystemResult sr;
    sr.name = systems[si].first;
    sr.pooled = sr.sitting = sr.standing = sr.smoothed = learn::ConfusionMatrix(k);
    for (int f = 0; f < nf; ++f) {
      const FoldOut& out = outs[f];
      if (out.skipped) continue;
      sr.pooled += out.cm[si];
      sr.smoothed += out.smooth[si];
      sr.sitting += out.sit[si];
      sr.standing += out.stand[si];
      sr.fold_accuracy.push_back(out.cm[si].accuracy());
      sr.fold_macro_f1.push_back(out.cm[si].macro_f1());
      sr.fold_smoothed_accuracy.push_back(out.smooth[si].accuracy());
      if (out.sit[si].total() > 0) sr.sitting_accuracy.push_back(out.sit[si].accuracy());
      if (out.stand[si].total() > 0) sr.standing_accuracy.push_back(out.stand[si].accuracy());
      for (const auto& [who, cm] : out.person[si]) {
        auto it = sr.per_person.find(who);
        if (it == sr.per_person.end())
          it = sr.per_person.emplace(who, learn::ConfusionMatrix(k)).first;
        it->second += cm;
      }
      r.folds[f]["results"][sr.name] = out.info[si];
    }
    r.systems.insert(r.systems.begin() + static_cast<long>(si), std::move(sr));
  }
  for (int f = 0; f < nf; ++f) {
    if (!r.folds[f].contains("test_frames")) {
      r.folds[f]["test_frames"] = folds[f].test.size();
      r.folds[f]["train_frames"] = folds[f].train.size();
      r.folds[f]["frame_stride"] = 1;
      r.folds[f]["classes_without_training_frames"] = Json::array();
    }
    if (outs[f].skipped && !r.folds[f].contains("skipped"))
      r.folds[f]["skipped"] = "its training frames show fewer than 2 classes";
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace hsm::eval
