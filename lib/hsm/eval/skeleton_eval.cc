#include "hsm/eval/skeleton_eval.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "hsm/core/error.h"
#include "hsm/io/timeline.h"

namespace hsm::eval {
namespace {

using learn::ConfusionMatrix;
using learn::SkeletonClassifier;
using learn::SkeletonSystem;
using perception::Posture;

std::string Fixed(double v, int digits = 3) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string MeanStdText(const std::vector<double>& v) {
  if (v.empty()) return "-";
  const learn::MeanAndStd m = learn::MeanStd(v);
  return Fixed(m.mean) + " ± " + Fixed(m.std) + " (" + std::to_string(m.n) + ")";
}

// Appends " v |" (a Markdown table cell). Also sidesteps GCC 12's false -Wrestrict on
// `" " + std::string`.
void Cell(std::string* md, const std::string& v) {
  md->push_back(' ');
  md->append(v);
  md->append(" |");
}

Json MeanStdJson(const std::vector<double>& v) {
  const learn::MeanAndStd m = learn::MeanStd(v);
  return Json{{"mean", m.mean}, {"std", m.std}, {"n", m.n}};
}

}  // namespace

SkeletonLabelling LabelFrames(const perception::FeatureTable& t, const std::string& mapping_path) {
  std::set<std::string> names;
  for (const auto& s : t.sequences)
    if (!s.activity.empty()) names.insert(s.activity);
  const std::vector<std::string> activities(names.begin(), names.end());
  HSM_CHECK(!activities.empty(), DataError,
            "no sequence of the feature table has an activity label (use a data set whose file "
            "names or labels CSV give them)");
  SkeletonLabelling out;
  out.mapping = mapping_path;
  std::vector<int> index(activities.size());
  if (mapping_path.empty()) {
    out.labels = LabelSet(activities);
    for (size_t i = 0; i < index.size(); ++i) index[i] = static_cast<int>(i);
  } else {
    const io::LabelMapping m = io::LoadLabelMapping(mapping_path, activities, true);
    out.labels = m.to;
    index = m.index;
  }
  auto class_of = [&](const std::string& activity) {
    const auto it = std::lower_bound(activities.begin(), activities.end(), activity);
    return it == activities.end() || *it != activity ? -1 : index[it - activities.begin()];
  };
  long invalid = 0, excluded = 0, unlabelled = 0;
  std::vector<long> per_class(out.labels.size(), 0);
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    const auto& seq = t.sequences[row.sequence];
    if (seq.activity.empty()) {
      ++unlabelled;
      continue;
    }
    if (!row.features.valid) {
      ++invalid;
      continue;
    }
    const int c = class_of(seq.activity);
    if (c < 0) {
      ++excluded;
      continue;
    }
    out.frames.rows.push_back(static_cast<int>(r));
    out.frames.y.push_back(c);
    out.frames.person.push_back(seq.person);
    ++per_class[c];
  }
  HSM_CHECK(!out.frames.rows.empty(), DataError, "no labelled frame: ", invalid, " invalid, ",
            excluded, " of activities the mapping excludes, ", unlabelled, " without an activity");
  Json pc = Json::object();
  for (int c = 0; c < out.labels.size(); ++c) pc[out.labels.name(c)] = per_class[c];
  out.counts = {
      {"frames", t.rows.size()},         {"labelled", out.frames.rows.size()}, {"invalid", invalid},
      {"excluded_by_mapping", excluded}, {"without_activity", unlabelled},     {"per_class", pc}};
  return out;
}

void AppendDataSetTable(const perception::FeatureTable& from, const std::string& name,
                        std::set<std::string>* names, perception::FeatureTable* to) {
  HSM_CHECK(!name.empty() && names->insert(name).second, DataError, "data set name '", name,
            "' is empty or given twice");
  const int seq0 = static_cast<int>(to->sequences.size());
  for (perception::FeatureSequenceInfo s : from.sequences) {
    s.id = name + "/" + s.id;
    s.person = name + "/" + s.person;
    to->sequences.push_back(std::move(s));
  }
  for (perception::FeatureRow r : from.rows) {
    r.sequence += seq0;
    to->rows.push_back(std::move(r));
  }
}

CombinedSkeletonSets CombineSkeletonSets(const std::vector<SkeletonSet>& sets) {
  HSM_CHECK(sets.size() >= 2, DataError, "combining data sets needs at least two (got ",
            sets.size(), ")");
  CombinedSkeletonSets out;
  SkeletonLabelling& lab = out.labelling;
  std::set<std::string> names;
  Json per_set = Json::object();
  long invalid = 0, excluded = 0, unlabelled = 0;
  std::vector<long> per_class;
  for (const SkeletonSet& set : sets) {
    const int row0 = static_cast<int>(out.table.rows.size());
    AppendDataSetTable(set.table, set.name, &names, &out.table);
    const SkeletonLabelling one = LabelFrames(set.table, set.mapping);
    if (per_class.empty()) {
      lab.labels = one.labels;
      lab.mapping = set.mapping;
      per_class.assign(one.labels.size(), 0);
    }
    HSM_CHECK(one.labels == lab.labels, DataError, set.mapping, ": its classes (",
              Json(one.labels.names()).dump(), ") differ from ", lab.mapping, "'s (",
              Json(lab.labels.names()).dump(), "): every set must map onto the same classes");
    for (size_t i = 0; i < one.frames.rows.size(); ++i) {
      lab.frames.rows.push_back(row0 + one.frames.rows[i]);
      lab.frames.y.push_back(one.frames.y[i]);
      lab.frames.person.push_back(set.name + "/" + one.frames.person[i]);
      lab.dataset.push_back(set.name);
      ++per_class[one.frames.y[i]];
    }
    invalid += one.counts["invalid"].get<long>();
    excluded += one.counts["excluded_by_mapping"].get<long>();
    unlabelled += one.counts["without_activity"].get<long>();
    per_set[set.name] = one.counts;
  }
  Json pc = Json::object();
  for (int c = 0; c < lab.labels.size(); ++c) pc[lab.labels.name(c)] = per_class[c];
  lab.counts = {{"frames", out.table.rows.size()},
                {"labelled", lab.frames.rows.size()},
                {"invalid", invalid},
                {"excluded_by_mapping", excluded},
                {"without_activity", unlabelled},
                {"per_class", pc},
                {"per_set", per_set}};
  return out;
}

ProtocolResult RunSkeletonProtocol(const perception::FeatureTable& t, const SkeletonLabelling& lab,
                                   const std::string& protocol,
                                   const learn::SkeletonTrainOptions& options, double r_split_mm,
                                   uint64_t seed, int threads, double smooth_window_s,
                                   const std::function<void(int, int)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  const int k = lab.labels.size();
  const learn::LabelledFrames& all = lab.frames;
  std::vector<learn::Fold> folds;
  if (protocol == "lopo") {
    const std::set<std::string> persons(all.person.begin(), all.person.end());
    HSM_CHECK(persons.size() >= 2, DataError,
              "leave-one-person-out needs labelled frames of at "
              "least 2 persons (found ",
              persons.size(), ")");
    folds = learn::LeaveOneGroupOut(all.person);
  } else if (protocol == "lfo") {
    folds = learn::LeaveFramesOut(static_cast<int>(all.rows.size()), options.lfo_test_fraction,
                                  options.lfo_repeats, seed, all.y);
  } else if (protocol == "lodo") {
    const std::set<std::string> sets(lab.dataset.begin(), lab.dataset.end());
    HSM_CHECK(lab.dataset.size() == all.rows.size() && sets.size() >= 2, DataError,
              "leave-one-data-set-out needs labelled frames of at least 2 data sets (found ",
              sets.size(), ")");
    folds = learn::LeaveOneGroupOut(lab.dataset);
  } else {
    throw UsageError("unknown protocol '" + protocol + "' (expected lopo, lfo or lodo)");
  }
  std::vector<bool> present(k, false);
  for (int c : all.y) present[c] = true;

  ProtocolResult r;
  r.protocol = protocol;
  const bool posture = options.models == "posture";
  std::vector<SkeletonSystem> systems = {SkeletonSystem::kJoint};
  if (posture) systems.insert(systems.begin(), SkeletonSystem::kPosture);
  for (SkeletonSystem s : systems) {
    SystemResult sr;
    sr.name = s == SkeletonSystem::kPosture ? "posture" : "joint";
    sr.pooled = sr.sitting = sr.standing = sr.smoothed = ConfusionMatrix(k);
    r.systems.push_back(std::move(sr));
  }
  // The baseline every system must beat: each test frame gets the context most frequent among
  // the fold's training frames (ties: the first label), whatever its input.
  {
    SystemResult sr;
    sr.name = "majority";
    sr.pooled = sr.sitting = sr.standing = sr.smoothed = ConfusionMatrix(k);
    r.systems.push_back(std::move(sr));
  }
  const size_t majority_system = systems.size();
  std::vector<double> p(k);
  if (progress) progress(0, static_cast<int>(folds.size()));
  for (size_t f = 0; f < folds.size(); ++f) {
    const learn::Fold& fold = folds[f];
    const learn::LabelledFrames train =
        all.Subset(fold.train).Strided(t, options.StrideFor(fold.train.size()));
    Json fj = {{"name", fold.name},
               {"train_frames", train.rows.size()},
               {"frame_stride", options.StrideFor(fold.train.size())},
               {"test_frames", fold.test.size()}};
    std::vector<bool> in_train(k, false);
    for (int c : train.y) in_train[c] = true;
    Json missing = Json::array();
    for (int c = 0; c < k; ++c)
      if (present[c] && !in_train[c]) missing.push_back(lab.labels.name(c));
    fj["classes_without_training_frames"] = missing;
    int train_classes = 0;
    for (int c = 0; c < k; ++c) train_classes += in_train[c];
    if (train_classes < 2) {
      // No classifier can be trained: the fold is reported as skipped, not scored.
      fj["skipped"] = "its training frames show fewer than 2 classes";
      r.folds.push_back(fj);
      if (progress) progress(static_cast<int>(f + 1), static_cast<int>(folds.size()));
      continue;
    }
    const SkeletonClassifier model =
        SkeletonClassifier::Train(t, train, lab.labels, options, r_split_mm, seed, threads);
    fj["models"] = model.Summary();
    std::vector<long> train_count(k, 0);
    for (int i : fold.train) ++train_count[all.y[i]];
    const int majority = static_cast<int>(std::max_element(train_count.begin(), train_count.end()) -
                                          train_count.begin());
    Json acc = Json::object();
    for (size_t si = 0; si <= systems.size(); ++si) {
      SystemResult& sr = r.systems[si];
      ConfusionMatrix cm(k), sit(k), stand(k), smooth_cm(k);
      TrailingMean smooth(k, smooth_window_s);
      int last_seq = -1;
      for (int i : fold.test) {
        const perception::FeatureRow& row = t.rows[all.rows[i]];
        const auto& features = row.features;
        if (si == majority_system) {
          std::fill(p.begin(), p.end(), 0.0);
          p[majority] = 1;
        } else {
          model.Probabilities(t, all.rows[i], p, systems[si]);
        }
        const int pred = Argmax(p);
        const int truth = all.y[i];
        cm.Add(truth, pred);
        if (row.sequence != last_seq) {
          smooth.Reset();
          last_seq = row.sequence;
        }
        smooth_cm.Add(truth, Argmax(smooth.Add(row.time_s, p)));
        (features.posture == Posture::kSitting ? sit : stand).Add(truth, pred);
        auto it = sr.per_person.find(all.person[i]);
        if (it == sr.per_person.end())
          it = sr.per_person.emplace(all.person[i], ConfusionMatrix(k)).first;
        it->second.Add(truth, pred);
      }
      sr.pooled += cm;
      sr.smoothed += smooth_cm;
      sr.fold_smoothed_accuracy.push_back(smooth_cm.accuracy());
      sr.sitting += sit;
      sr.standing += stand;
      sr.fold_accuracy.push_back(cm.accuracy());
      sr.fold_macro_f1.push_back(cm.macro_f1());
      if (sit.total() > 0) sr.sitting_accuracy.push_back(sit.accuracy());
      if (stand.total() > 0) sr.standing_accuracy.push_back(stand.accuracy());
      acc[sr.name] = {{"accuracy", cm.accuracy()},
                      {"smoothed_accuracy", smooth_cm.accuracy()},
                      {"macro_f1", cm.macro_f1()},
                      {"sitting_frames", sit.total()},
                      {"standing_frames", stand.total()}};
    }
    fj["results"] = acc;
    r.folds.push_back(fj);
    if (progress) progress(static_cast<int>(f + 1), static_cast<int>(folds.size()));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

Json ProtocolToJson(const ProtocolResult& r, const LabelSet& labels) {
  Json systems = Json::object();
  for (const SystemResult& s : r.systems) {
    Json persons = Json::object();
    for (const auto& [name, cm] : s.per_person) persons[name] = cm.accuracy();
    systems[s.name] = {{"accuracy", MeanStdJson(s.fold_accuracy)},
                       {"macro_f1_over_folds", MeanStdJson(s.fold_macro_f1)},
                       {"smoothed",
                        {{"accuracy", MeanStdJson(s.fold_smoothed_accuracy)},
                         {"pooled", s.smoothed.ToJson(labels.names())}}},
                       {"pooled", s.pooled.ToJson(labels.names())},
                       {"per_person_accuracy", persons},
                       {"sitting",
                        {{"accuracy", MeanStdJson(s.sitting_accuracy)},
                         {"pooled", s.sitting.ToJson(labels.names())}}},
                       {"standing",
                        {{"accuracy", MeanStdJson(s.standing_accuracy)},
                         {"pooled", s.standing.ToJson(labels.names())}}}};
  }
  return Json{{"protocol", r.protocol}, {"folds", r.folds}, {"systems", systems}};
}

std::string ProtocolMarkdown(const ProtocolResult& r, const LabelSet& labels) {
  std::string md;
  const std::string title =
      r.protocol == "lopo"   ? "Leave one person out (user-independent)"
      : r.protocol == "lodo" ? "Leave one data set out (every parameter chosen on the other sets)"
                             : "Leave frames out (user-dependent)";
  md += "## " + title + "\n\n";
  md += std::to_string(r.folds.size()) +
        " folds. Accuracy is the mean ± sample std over folds (number of folds); pooled counts "
        "every test frame once per fold it is in.\n\n";
  md +=
      "| system | accuracy | pooled accuracy | macro-F1 (pooled) | sitting | standing | "
      "smoothed |\n";
  md += "| --- | --- | ---: | ---: | --- | --- | --- |\n";
  for (const SystemResult& s : r.systems)
    md += "| " + s.name + " | " + MeanStdText(s.fold_accuracy) + " | " +
          Fixed(s.pooled.accuracy()) + " | " + Fixed(s.pooled.macro_f1()) + " | " +
          MeanStdText(s.sitting_accuracy) + " | " + MeanStdText(s.standing_accuracy) + " | " +
          MeanStdText(s.fold_smoothed_accuracy) + " |\n";
  md +=
      "\nSmoothed: each frame scored by the mean distribution over the trailing window of its "
      "sequence's test frames (classify.window_s), as `hsm classify` writes its evidence.\n";
  if (r.protocol == "lodo") {
    // Each held-out set: the figure on data no parameter was chosen on.
    md += "\n### Per held-out data set\n\n| held-out set | test frames |";
    for (const SystemResult& s : r.systems) Cell(&md, s.name);
    md += "\n| --- | ---: |";
    for (size_t i = 0; i < r.systems.size(); ++i) md += " ---: |";
    md += "\n";
    for (const Json& f : r.folds) {
      md += "| " + f["name"].get<std::string>() + " |";
      Cell(&md, std::to_string(f["test_frames"].get<long>()));
      for (const SystemResult& s : r.systems)
        Cell(&md, f.contains("results") ? Fixed(f["results"][s.name]["accuracy"].get<double>())
                                        : std::string("-"));
      md += "\n";
    }
  }
  md += "\n### Per-class recall (pooled)\n\n| class | support |";
  for (const SystemResult& s : r.systems) Cell(&md, s.name);
  md += "\n| --- | ---: |";
  for (size_t i = 0; i < r.systems.size(); ++i) md += " ---: |";
  md += "\n";
  const ConfusionMatrix& ref = r.systems.front().pooled;
  for (int c = 0; c < labels.size(); ++c) {
    if (ref.truth_count(c) == 0) continue;
    md += "| " + labels.name(c) + " | " + std::to_string(ref.truth_count(c)) + " |";
    for (const SystemResult& s : r.systems) Cell(&md, Fixed(*s.pooled.recall(c)));
    md += "\n";
  }
  md += "\n### Per-person accuracy\n\n| person |";
  for (const SystemResult& s : r.systems) Cell(&md, s.name);
  md += "\n| --- |";
  for (size_t i = 0; i < r.systems.size(); ++i) md += " ---: |";
  md += "\n";
  for (const auto& [person, cm] : r.systems.front().per_person) {
    md += "| " + (person.empty() ? std::string("(none)") : person) + " |";
    for (const SystemResult& s : r.systems) Cell(&md, Fixed(s.per_person.at(person).accuracy()));
    md += "\n";
  }
  for (const SystemResult& s : r.systems) {
    md += "\n### Confusion matrix, " + s.name + " (rows truth, columns prediction)\n\n|  |";
    std::vector<int> shown;
    for (int c = 0; c < labels.size(); ++c)
      if (s.pooled.truth_count(c) > 0 || s.pooled.predicted_count(c) > 0) shown.push_back(c);
    for (int c : shown) Cell(&md, labels.name(c));
    md += "\n| --- |";
    for (size_t i = 0; i < shown.size(); ++i) md += " ---: |";
    md += "\n";
    for (int a : shown) {
      md += "| " + labels.name(a) + " |";
      for (int b : shown) Cell(&md, std::to_string(s.pooled.count(a, b)));
      md += "\n";
    }
  }
  // The parameters each fold's models chose.
  md +=
      "\n### Chosen (C, gamma) per fold\n\n| fold | train frames | stride | joint | sitting | "
      "standing |\n| --- | ---: | ---: | --- | --- | --- |\n";
  for (const Json& f : r.folds) {
    md += "| " + f["name"].get<std::string>() + " |";
    Cell(&md, std::to_string(f["train_frames"].get<long>()));
    Cell(&md, std::to_string(f["frame_stride"].get<int>()));
    for (const char* part : {"joint", "sitting", "standing"}) {
      const Json* sel = nullptr;
      if (f.contains("models") && f["models"][part].contains("selection"))
        sel = &f["models"][part]["selection"];
      Cell(&md, sel ? "C " + Fixed((*sel)["c"].get<double>(), 3) + ", gamma " +
                          Fixed((*sel)["gamma"].get<double>(), 3)
                    : std::string("-"));
    }
    md += "\n";
  }
  // Folds that could not be trained.
  std::string skipped;
  for (const Json& f : r.folds)
    if (f.contains("skipped"))
      skipped +=
          "- " + f["name"].get<std::string>() + ": " + f["skipped"].get<std::string>() + "\n";
  if (!skipped.empty()) md += "\nSkipped folds (not in the figures above):\n\n" + skipped;
  // Folds whose training lacked a class.
  std::string missing;
  for (const Json& f : r.folds)
    if (!f["classes_without_training_frames"].empty())
      missing += "- " + f["name"].get<std::string>() + ": " +
                 f["classes_without_training_frames"].dump() + "\n";
  if (!missing.empty())
    md +=
        "\nFolds whose training frames lack a class (its frames can only be misclassified; the "
        "calibrated model gives it ~0 probability):\n\n" +
        missing;
  md += "\n";
  return md;
}

FeatureShifts FeatureShiftsBySet(const perception::FeatureTable& t, const SkeletonLabelling& lab,
                                 perception::FeatureSet set, double r_split_mm, double window_s) {
  HSM_CHECK(!lab.dataset.empty() && lab.dataset.size() == lab.frames.rows.size(), DataError,
            "feature shifts need a table combined from several data sets");
  FeatureShifts out;
  std::map<std::string, int> index;
  std::vector<int> set_of(lab.dataset.size());
  for (size_t i = 0; i < lab.dataset.size(); ++i) {
    const auto [it, fresh] = index.emplace(lab.dataset[i], static_cast<int>(out.sets.size()));
    if (fresh) out.sets.push_back(lab.dataset[i]);
    set_of[i] = it->second;
  }
  const std::vector<std::string> names = perception::FeatureNames(set);
  const size_t nsets = out.sets.size();
  out.features.resize(names.size());
  for (size_t f = 0; f < names.size(); ++f) {
    out.features[f].feature = names[f];
    out.features[f].values.resize(nsets);
  }
  std::vector<std::vector<int>> class_of(nsets);  // per set: the class of each value, in order
  std::vector<double> x(perception::FeatureDim(set));
  for (size_t i = 0; i < lab.frames.rows.size(); ++i) {
    perception::TableFeatureVector(t, lab.frames.rows[i], set, r_split_mm, window_s, x);
    for (size_t f = 0; f < names.size(); ++f) out.features[f].values[set_of[i]].push_back(x[f]);
    class_of[set_of[i]].push_back(lab.frames.y[i]);
  }
  // Set s's values of feature f in class c.
  auto in_class = [&](const FeatureShift& fs, size_t s, int c) {
    std::vector<double> v;
    for (size_t i = 0; i < fs.values[s].size(); ++i)
      if (class_of[s][i] == c) v.push_back(fs.values[s][i]);
    return v;
  };
  constexpr size_t kMinClassFrames = 20;
  for (size_t f = 0; f < names.size(); ++f) {
    FeatureShift& fs = out.features[f];
    for (const auto& v : fs.values) fs.per_set.push_back(learn::MeanStd(v));
    for (size_t a = 0; a < nsets; ++a)
      for (size_t b = a + 1; b < nsets; ++b) {
        const double d = learn::KsDistance(fs.values[a], fs.values[b]);
        if (d > fs.ks || fs.pair.empty()) fs.ks = d, fs.pair = out.sets[a] + " / " + out.sets[b];
      }
    double sum = 0;
    int classes = 0;
    for (int c = 0; c < lab.labels.size(); ++c) {
      std::vector<std::vector<double>> per_set(nsets);
      for (size_t a = 0; a < nsets; ++a) per_set[a] = in_class(fs, a, c);
      double worst = -1;
      for (size_t a = 0; a < nsets; ++a)
        for (size_t b = a + 1; b < nsets; ++b)
          if (per_set[a].size() >= kMinClassFrames && per_set[b].size() >= kMinClassFrames)
            worst = std::max(worst, learn::KsDistance(per_set[a], per_set[b]));
      if (worst >= 0) sum += worst, ++classes;
    }
    if (classes > 0) fs.ks_within_class = sum / classes;
  }
  return out;
}

}  // namespace hsm::eval
