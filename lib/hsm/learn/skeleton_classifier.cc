#include "hsm/learn/skeleton_classifier.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "hsm/core/error.h"

namespace hsm::learn {
namespace {

using perception::FeatureTable;
using perception::Posture;

Matrix FeatureMatrix(const FeatureTable& t, std::span<const int> rows, perception::FeatureSet set,
                     double r_split_mm, double window_s) {
  Matrix x(static_cast<int>(rows.size()), perception::FeatureDim(set));
  for (size_t i = 0; i < rows.size(); ++i)
    perception::TableFeatureVector(t, rows[i], set, r_split_mm, window_s,
                                   x.Row(static_cast<int>(i)));
  return x;
}

// Room for the longest feature vector (the quantised set's 31 values).
constexpr int kMaxFeatureDim = 64;

int DistinctClasses(std::span<const int> y) {
  return static_cast<int>(std::set(y.begin(), y.end()).size());
}

}  // namespace

void SkeletonTrainOptions::Check() const {
  HSM_CHECK(std::isfinite(window_s) && window_s > 0, ConfigError,
            "skeleton_train.window_s must be > 0 (got ", window_s, ")");
  HSM_CHECK(models == "posture" || models == "joint", ConfigError,
            "skeleton_train.models must be posture or joint (got '", models, "')");
  HSM_CHECK(frame_stride >= 0, ConfigError,
            "skeleton_train.frame_stride must be >= 1, or 0 for auto (got ", frame_stride, ")");
  HSM_CHECK(auto_max_train_frames >= 1, ConfigError,
            "skeleton_train.auto_max_train_frames must be >= 1 (got ", auto_max_train_frames, ")");
  HSM_CHECK(!grid.c.empty() && !grid.gamma.empty(), ConfigError,
            "skeleton_train.grid needs at least one c and one gamma");
  for (double v : grid.c)
    HSM_CHECK(std::isfinite(v) && v > 0, ConfigError,
              "skeleton_train.grid.c values must be > 0 (got ", v, ")");
  for (double v : grid.gamma)
    HSM_CHECK(std::isfinite(v) && v > 0, ConfigError,
              "skeleton_train.grid.gamma values must be > 0 (got ", v, ")");
  HSM_CHECK(inner_folds >= 2, ConfigError, "skeleton_train.inner_folds must be >= 2 (got ",
            inner_folds, ")");
  HSM_CHECK(c.has_value() == gamma.has_value(), ConfigError,
            "skeleton_train.c and skeleton_train.gamma must be given together (or neither)");
  if (c) {
    HSM_CHECK(std::isfinite(*c) && *c > 0, ConfigError, "skeleton_train.c must be > 0 (got ", *c,
              ")");
    HSM_CHECK(std::isfinite(*gamma) && *gamma > 0, ConfigError,
              "skeleton_train.gamma must be > 0 (got ", *gamma, ")");
  }
  HSM_CHECK(calibration_folds >= 2, ConfigError,
            "skeleton_train.calibration_folds must be >= 2 (got ", calibration_folds, ")");
  HSM_CHECK(std::isfinite(calibration_l2) && calibration_l2 > 0, ConfigError,
            "skeleton_train.calibration_l2 must be > 0 (got ", calibration_l2, ")");
  HSM_CHECK(min_posture_frames >= 1, ConfigError,
            "skeleton_train.min_posture_frames must be >= 1 (got ", min_posture_frames, ")");
  HSM_CHECK(lfo_test_fraction > 0 && lfo_test_fraction < 1, ConfigError,
            "skeleton_train.lfo_test_fraction must be in (0, 1) (got ", lfo_test_fraction, ")");
  HSM_CHECK(lfo_repeats >= 1, ConfigError, "skeleton_train.lfo_repeats must be >= 1 (got ",
            lfo_repeats, ")");
}

Json SkeletonTrainOptions::ToJson() const {
  return Json{{"feature_set", perception::FeatureSetName(feature_set)},
              {"window_s", window_s},
              {"models", models},
              {"frame_stride", frame_stride},
              {"auto_max_train_frames", auto_max_train_frames},
              {"grid", {{"c", grid.c}, {"gamma", grid.gamma}}},
              {"inner_folds", inner_folds},
              {"c", c ? Json(*c) : Json(nullptr)},
              {"gamma", gamma ? Json(*gamma) : Json(nullptr)},
              {"calibration_folds", calibration_folds},
              {"calibrate", calibrate},
              {"calibration_l2", calibration_l2},
              {"min_posture_frames", min_posture_frames},
              {"lfo_test_fraction", lfo_test_fraction},
              {"lfo_repeats", lfo_repeats}};
}

SkeletonTrainOptions ReadSkeletonTrainOptions(const Config& c) {
  SkeletonTrainOptions o;
  std::string fs;
  if (c.Get("feature_set", &fs)) {
    try {
      o.feature_set = perception::ParseFeatureSet(fs);
    } catch (const UsageError& e) {
      throw ConfigError(c.Where("feature_set") + e.what());
    }
  }
  c.Get("window_s", &o.window_s);
  c.Get("models", &o.models);
  c.Get("frame_stride", &o.frame_stride);
  c.Get("auto_max_train_frames", &o.auto_max_train_frames);
  const Config g = c.Child("grid");
  g.Get("c", &o.grid.c);
  g.Get("gamma", &o.grid.gamma);
  c.Get("inner_folds", &o.inner_folds);
  // c and gamma: a number fixes the parameter (no search); absent or null searches the grid.
  for (auto [key, dst] : {std::pair{"c", &o.c}, std::pair{"gamma", &o.gamma}}) {
    YAML::Node n;
    double v = 0;
    if (c.Get(key, &n) && !n.IsNull() && c.Get(key, &v)) *dst = v;
  }
  c.Get("calibration_folds", &o.calibration_folds);
  c.Get("calibrate", &o.calibrate);
  c.Get("calibration_l2", &o.calibration_l2);
  c.Get("min_posture_frames", &o.min_posture_frames);
  c.Get("lfo_test_fraction", &o.lfo_test_fraction);
  c.Get("lfo_repeats", &o.lfo_repeats);
  o.Check();
  return o;
}

int SkeletonTrainOptions::StrideFor(size_t labelled_frames) const {
  if (frame_stride > 0) return frame_stride;
  const size_t m = static_cast<size_t>(auto_max_train_frames);
  return static_cast<int>(std::max<size_t>(1, (labelled_frames + m - 1) / m));
}

LabelledFrames LabelledFrames::Subset(std::span<const int> indices) const {
  LabelledFrames s;
  for (int i : indices) {
    s.rows.push_back(rows.at(i));
    s.y.push_back(y.at(i));
    s.person.push_back(person.at(i));
  }
  return s;
}

LabelledFrames LabelledFrames::Strided(const FeatureTable& t, int stride) const {
  if (stride <= 1) return *this;
  std::vector<int> keep;
  int last_seq = -1, pos = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const int seq = t.rows.at(rows[i]).sequence;
    if (seq != last_seq) {
      last_seq = seq;
      pos = 0;
    }
    if (pos++ % stride == 0) keep.push_back(static_cast<int>(i));
  }
  return Subset(keep);
}

SkeletonClassifier::Part SkeletonClassifier::TrainPart(const FeatureTable& t,
                                                       const LabelledFrames& frames, int k,
                                                       const SkeletonTrainOptions& o,
                                                       double r_split_mm, uint64_t seed,
                                                       int threads) {
  Part p;
  Matrix x = FeatureMatrix(t, frames.rows, o.feature_set, r_split_mm, o.window_s);
  p.scaler = Standardizer::Fit(x);
  p.scaler.Transform(&x);
  p.frames = static_cast<long>(frames.rows.size());
  p.class_frames.assign(k, 0);
  for (int c : frames.y) ++p.class_frames.at(c);
  CalibratedSvmOptions co;
  if (o.c) {
    co.svm.c = *o.c;
    co.svm.gamma = *o.gamma;
    p.selection = {{"c", *o.c}, {"gamma", *o.gamma}, {"protocol", "fixed"}};
  } else {
    const SvmSelection s =
        SelectSvmParams(x, frames.y, frames.person, o.grid, o.inner_folds, seed, threads);
    co.svm.c = s.c;
    co.svm.gamma = s.gamma;
    p.selection = s.ToJson();
  }
  co.calibration_folds = o.calibration_folds;
  co.calibrate = o.calibrate;
  co.seed = seed;
  co.l2 = o.calibration_l2;
  co.threads = threads;
  p.svm = CalibratedSvm::Train(x, frames.y, k, co, frames.person);
  return p;
}

SkeletonClassifier SkeletonClassifier::Train(const FeatureTable& t, const LabelledFrames& frames,
                                             const LabelSet& labels, const SkeletonTrainOptions& o,
                                             double r_split_mm, uint64_t seed, int threads) {
  o.Check();
  HSM_CHECK(!frames.rows.empty(), DataError, "skeleton classifier: no labelled frames to train on");
  HSM_CHECK(DistinctClasses(frames.y) >= 2, DataError,
            "skeleton classifier: the training frames show only one class (",
            labels.name(frames.y[0]), "); a classifier needs at least two");
  SkeletonClassifier m;
  m.labels_ = labels;
  m.feature_set_ = o.feature_set;
  m.r_split_mm_ = r_split_mm;
  m.window_s_ = o.window_s;
  m.models_ = o.models;
  m.joint_ = TrainPart(t, frames, labels.size(), o, r_split_mm, seed, threads);
  m.absent_ = Json::object();
  if (o.models == "posture") {
    for (Posture posture : {Posture::kSitting, Posture::kStanding}) {
      std::vector<int> idx;
      for (size_t i = 0; i < frames.rows.size(); ++i)
        if (t.rows[frames.rows[i]].features.posture == posture) idx.push_back(static_cast<int>(i));
      const LabelledFrames sub = frames.Subset(idx);
      const std::string name(perception::PostureName(posture));
      std::optional<Part>& slot = posture == Posture::kSitting ? m.sitting_ : m.standing_;
      if (static_cast<int>(sub.rows.size()) < o.min_posture_frames) {
        m.absent_[name] = internal::Concat(sub.rows.size(), " training frames (fewer than ",
                                           "min_posture_frames = ", o.min_posture_frames,
                                           "): served by the joint model");
      } else if (DistinctClasses(sub.y) < 2) {
        m.absent_[name] =
            internal::Concat("its ", sub.rows.size(), " training frames show one class (",
                             labels.name(sub.y[0]), "): served by the joint model");
      } else {
        slot = TrainPart(t, sub, labels.size(), o, r_split_mm, seed, threads);
      }
    }
  }
  return m;
}

bool SkeletonClassifier::has_posture_model(Posture p) const {
  return p == Posture::kSitting ? sitting_.has_value() : standing_.has_value();
}

const SkeletonClassifier::Part& SkeletonClassifier::Route(const perception::SkeletonFeatures& f,
                                                          SkeletonSystem system) const {
  if (system == SkeletonSystem::kPosture) {
    if (f.posture == Posture::kSitting && sitting_) return *sitting_;
    if (f.posture == Posture::kStanding && standing_) return *standing_;
  }
  return joint_;
}

void SkeletonClassifier::Score(const perception::SkeletonFeatures& f, std::span<double> x,
                               std::span<double> out, SkeletonSystem system) const {
  const Part& p = Route(f, system);
  p.scaler.Transform(x);
  p.svm.Probabilities(x, out);
}

void SkeletonClassifier::Probabilities(const FeatureTable& t, int row, std::span<double> out,
                                       SkeletonSystem system) const {
  double buf[kMaxFeatureDim];
  const std::span<double> x(buf, static_cast<size_t>(perception::FeatureDim(feature_set_)));
  perception::TableFeatureVector(t, row, feature_set_, r_split_mm_, window_s_, x);
  Score(t.rows[row].features, x, out, system);
}

void SkeletonClassifier::Probabilities(const perception::SkeletonFeatures& f, std::span<double> out,
                                       SkeletonSystem system) const {
  double buf[kMaxFeatureDim];
  const std::span<double> x(buf, static_cast<size_t>(perception::FeatureDim(feature_set_)));
  perception::FeatureVector(f, feature_set_, r_split_mm_, x);  // UsageError for windowed
  Score(f, x, out, system);
}

Json SkeletonClassifier::PartToJson(const Part& p) {
  return Json{{"frames", p.frames},
              {"class_frames", p.class_frames},
              {"selection", p.selection},
              {"scaler", p.scaler.ToJson()},
              {"svm", p.svm.ToJson()}};
}

SkeletonClassifier::Part SkeletonClassifier::PartFromJson(const Json& j) {
  Part p;
  try {
    p.frames = j.at("frames").get<long>();
    p.class_frames = j.at("class_frames").get<std::vector<long>>();
    p.selection = j.at("selection");
    p.scaler = Standardizer::FromJson(j.at("scaler"));
    p.svm = CalibratedSvm::FromJson(j.at("svm"));
  } catch (const Json::exception& e) {
    throw DataError(std::string("skeleton model: bad model part: ") + e.what());
  }
  return p;
}

Json SkeletonClassifier::Summary() const {
  auto part = [&](const std::optional<Part>& p, const char* name) -> Json {
    if (p)
      return Json{
          {"frames", p->frames}, {"class_frames", p->class_frames}, {"selection", p->selection}};
    return Json{
        {"absent", absent_.contains(name) ? absent_[name] : Json("not trained (models: joint)")}};
  };
  return Json{{"models", models_},
              {"joint",
               {{"frames", joint_.frames},
                {"class_frames", joint_.class_frames},
                {"selection", joint_.selection}}},
              {"sitting", part(sitting_, "sitting")},
              {"standing", part(standing_, "standing")}};
}

Json SkeletonClassifier::ToJson() const {
  Json j = JsonHeader("skeleton-model", 1);
  j["labels"] = labels_.names();
  j["feature_set"] = perception::FeatureSetName(feature_set_);
  j["r_split_mm"] = r_split_mm_;
  j["window_s"] = window_s_;
  j["models"] = models_;
  j["absent"] = absent_;
  j["joint"] = PartToJson(joint_);
  j["sitting"] = sitting_ ? PartToJson(*sitting_) : Json(nullptr);
  j["standing"] = standing_ ? PartToJson(*standing_) : Json(nullptr);
  return j;
}

SkeletonClassifier SkeletonClassifier::FromJson(const Json& j) {
  SkeletonClassifier m;
  try {
    m.labels_ = LabelSet(j.at("labels").get<std::vector<std::string>>());
    m.feature_set_ = perception::ParseFeatureSet(j.at("feature_set").get<std::string>());
    m.r_split_mm_ = j.at("r_split_mm").get<double>();
    m.window_s_ = j.value("window_s", 1.0);  // absent in models older than the windowed set
    m.models_ = j.at("models").get<std::string>();
    m.absent_ = j.at("absent");
    m.joint_ = PartFromJson(j.at("joint"));
    if (!j.at("sitting").is_null()) m.sitting_ = PartFromJson(j.at("sitting"));
    if (!j.at("standing").is_null()) m.standing_ = PartFromJson(j.at("standing"));
  } catch (const Json::exception& e) {
    throw DataError(std::string("skeleton model: ") + e.what());
  } catch (const UsageError& e) {
    throw DataError(std::string("skeleton model: ") + e.what());
  }
  HSM_CHECK(std::isfinite(m.window_s_) && m.window_s_ > 0, DataError,
            "skeleton model: window_s must be > 0 (got ", m.window_s_, ")");
  const int d = perception::FeatureDim(m.feature_set_);
  for (const Part* p :
       {&m.joint_, m.sitting_ ? &*m.sitting_ : nullptr, m.standing_ ? &*m.standing_ : nullptr}) {
    if (!p) continue;
    HSM_CHECK(p->scaler.dim() == d && p->svm.dim() == d && p->svm.k() == m.labels_.size(),
              DataError, "skeleton model: a model part does not fit ", d, " features and ",
              m.labels_.size(), " labels");
  }
  return m;
}

SkeletonClassifier SkeletonClassifier::FromJsonFile(const std::string& path) {
  const Json j = ReadJsonFile(path);
  CheckJsonFormat(j, "skeleton-model", 1, path);
  try {
    return FromJson(j);
  } catch (const DataError& e) {
    throw DataError(path + ": " + e.what());
  }
}

}  // namespace hsm::learn
