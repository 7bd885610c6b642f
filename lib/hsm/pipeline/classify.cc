#include "hsm/pipeline/classify.h"

#include <algorithm>
#include <cmath>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/io/observation_log.h"
#include "hsm/io/timeline.h"
#include "hsm/learn/skeleton_classifier.h"
#include "hsm/pipeline/skeleton_config.h"

namespace hsm::pipeline {

void RunClassify(const ClassifyCommandOptions& f) {
  SetQuiet(f.run.quiet);
  const Config cfg = LoadConfig(f.run);
  SkeletonConfig sc = ReadSkeletonConfig(cfg);
  cfg.Finish();
  ClassifyOptions& o = sc.classify;
  if (f.window_s >= 0) o.window_s = f.window_s;
  if (f.every_s >= 0) o.every_s = f.every_s;
  if (!f.source.empty()) o.source = f.source;
  if (!f.system.empty()) o.system = f.system;
  CheckAsUsage([&] { o.Check(); });
  HSM_CHECK(!f.place.empty(), UsageError, "--place must not be empty");
  HSM_CHECK(std::isfinite(f.start), UsageError, "--start must be a finite number of seconds");

  const learn::SkeletonClassifier model = learn::SkeletonClassifier::FromJsonFile(f.model);
  const LabelSet& labels = model.labels();
  const int k = labels.size();
  const perception::FeatureTable table = perception::ReadFeatureTable(f.features);
  const learn::SkeletonSystem system =
      o.system == "joint" ? learn::SkeletonSystem::kJoint : learn::SkeletonSystem::kPosture;

  // Optional ground truth from the activities.
  std::vector<int> truth_of(table.sequences.size(), -1);
  if (!f.mapping.empty()) {
    std::vector<std::string> activities;
    for (const auto& s : table.sequences)
      if (!s.activity.empty() &&
          std::find(activities.begin(), activities.end(), s.activity) == activities.end())
        activities.push_back(s.activity);
    const io::LabelMapping m = io::LoadLabelMapping(f.mapping, activities, true);
    HSM_CHECK(m.to == labels, UsageError, f.mapping, ": its labels differ from the model's");
    for (size_t s = 0; s < table.sequences.size(); ++s) {
      const auto it = std::find(activities.begin(), activities.end(), table.sequences[s].activity);
      if (it != activities.end()) truth_of[s] = m.index[it - activities.begin()];
    }
  }

  std::vector<TimedRecord> frames, evidence;
  long invalid = 0, classified = 0, correct = 0, scored = 0;
  std::vector<double> p(k);
  size_t r = 0;
  double offset = f.start;   // added to the frames' times
  double last_end = -1e300;  // latest frame time of the sequences so far
  bool overlap_warned = false;
  while (r < table.rows.size()) {
    // One sequence: rows [r, end).
    const int seq = table.rows[r].sequence;
    size_t end = r;
    while (end < table.rows.size() && table.rows[end].sequence == seq) ++end;
    if (f.back_to_back) {
      // This sequence starts 1 s after the previous one ended.
      offset -= table.rows[r].time_s;
    }
    TrailingMean smooth(k, o.window_s);
    double last_emit = -1e300;
    for (size_t i = r; i < end; ++i) {
      const perception::FeatureRow& row = table.rows[i];
      if (!row.features.valid) {
        ++invalid;
        continue;
      }
      model.Probabilities(table, static_cast<int>(i), p, system);
      ++classified;
      const double t = offset + row.time_s;
      io::Observation obs;
      obs.t = t;
      obs.place = f.place;
      if (truth_of[seq] >= 0) {
        obs.truth = labels.name(truth_of[seq]);
        ++scored;
        correct += Argmax(p) == truth_of[seq];
      }
      obs.evidence = {io::EvidenceTerm{o.source, Distribution(p.begin(), p.end()), {}}};
      frames.push_back({t, seq, obs});
      // Smoothing: mean of the distributions of the trailing window.
      const Distribution& mean = smooth.Add(row.time_s, p);
      if (row.time_s - last_emit >= o.every_s || o.every_s == 0) {
        obs.evidence[0].dist = mean;
        evidence.push_back({t, seq, obs});
        last_emit = row.time_s;
      }
    }
    if (f.back_to_back) offset += table.rows[end - 1].time_s + 1.0;
    // Sequences recorded at the same time at one place would mix: say so once.
    if (!f.back_to_back && !overlap_warned && r > 0 && table.rows[r].time_s < last_end) {
      LogWarning(internal::Concat("sequence '", table.sequences[seq].id,
                                  "' overlaps the previous ones in time at place '", f.place,
                                  "' (data-set sequences all start at 0: use --back-to-back)"));
      overlap_warned = true;
    }
    last_end = std::max(last_end, table.rows[end - 1].time_s);
    r = end;
  }
  HSM_CHECK(classified > 0, DataError, f.features, ": no valid frame to classify (", invalid,
            " invalid)");
  MakeDirs(f.run.out);
  const std::string ev_path = JoinPath(f.run.out, "evidence.jsonl");
  WriteSorted(JoinPath(f.run.out, "frames.jsonl"), labels, &frames);
  WriteSorted(ev_path, labels, &evidence);
  WriteProvenance(f.run.out, {{"classify", o.ToJson()},
                              {"model", f.model},
                              {"features", f.features},
                              {"place", f.place},
                              {"start", f.start},
                              {"mapping", f.mapping}});
  std::string acc;
  if (scored > 0)
    acc = internal::Concat("; per-frame accuracy against the mapped activities ",
                           static_cast<double>(correct) / scored, " (", scored, " frames)");
  LogInfo(internal::Concat(classified, " frames classified (", invalid, " invalid skipped), ",
                           evidence.size(), " smoothed records -> ", ev_path, acc));
}

}  // namespace hsm::pipeline
