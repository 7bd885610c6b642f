#include "hsm/eval/hog_eval.h"

#include <chrono>
#include <map>
#include <mutex>
#include <set>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/learn/cross_validation.h"
#include "hsm/learn/parallel.h"

namespace hsm::eval {

using learn::HogData;
using learn::HogModel;
using learn::HogSample;

CombinedHogSets CombineHogSets(std::vector<std::pair<std::string, HogData>> sets) {
  HSM_CHECK(sets.size() >= 2, DataError, "combining data sets needs at least two (got ",
            sets.size(), ")");
  CombinedHogSets out;
  HogData& d = out.data;
  std::set<std::string> names;
  Json per_set = Json::object();
  d.counts = Json::object();
  for (auto& [name, one] : sets) {
    AppendDataSetTable(one.skeleton, name, &names, &d.skeleton);
    if (d.views.empty() && d.samples.empty()) {
      d.labels = one.labels;
      d.hog = one.hog;
      d.segments = one.segments;
    }
    HSM_CHECK(one.labels == d.labels, DataError, name, ": its classes (",
              Json(one.labels.names()).dump(), ") differ from the first set's (",
              Json(d.labels.names()).dump(), "): every set must map onto the same classes");
    HSM_CHECK(one.hog.ToJson() == d.hog.ToJson() && one.segments == d.segments, DataError, name,
              ": HOG options or view segments differ from the first set's");
    const int view0 = static_cast<int>(d.views.size());
    for (learn::HogView v : one.views) {
      v.sequence = name + "/" + v.sequence;
      v.person = name + "/" + v.person;
      d.views.push_back(std::move(v));
    }
    for (HogSample& s : one.samples) {  // moved: the HOG vectors are most of the memory
      s.view += view0;
      d.samples.push_back(std::move(s));
      out.dataset.push_back(name);
    }
    // The sets' counts summed (numbers) and joined (the bad frames' reasons), and each set's own.
    for (const auto& [key, v] : one.counts.items()) {
      if (v.is_number_integer()) {
        d.counts[key] = d.counts.value(key, 0L) + v.get<long>();
      } else if (v.is_array()) {
        if (!d.counts.contains(key)) d.counts[key] = Json::array();
        for (const Json& e : v) d.counts[key].push_back(name + ": " + e.get<std::string>());
      }
    }
    per_set[name] = one.counts;
  }
  d.counts["samples"] = d.samples.size();
  d.counts["views"] = d.views.size();
  d.counts["data_sets"] = per_set;
  Json pc = Json::object();
  std::vector<long> n(d.labels.size(), 0);
  for (const HogSample& s : d.samples) ++n[s.context];
  for (int c = 0; c < d.labels.size(); ++c) pc[d.labels.name(c)] = n[c];
  d.counts["per_class"] = pc;
  return out;
}

ProtocolResult RunHogProtocol(const HogData& d, const std::string& protocol,
                              const HogProtocolOptions& o,
                              const std::function<void(int, int)>& progress,
                              const std::vector<std::string>& dataset) {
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
  } else if (protocol == "lodo") {
    const std::set<std::string> sets(dataset.begin(), dataset.end());
    HSM_CHECK(dataset.size() == d.samples.size() && sets.size() >= 2, DataError,
              "leave-one-data-set-out needs frames of at least 2 data sets (found ", sets.size(),
              ")");
    lab.dataset = dataset;
    folds = learn::LeaveOneGroupOut(dataset);
  } else {
    throw UsageError("unknown protocol '" + protocol + "' (expected lopo, lfo or lodo)");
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
