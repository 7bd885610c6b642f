#include "hsm/io/bag_skeletons.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>
#include <string_view>
#include <utility>

#include "hsm/core/error.h"
#include "hsm/core/limits.h"
#include "hsm/core/log.h"

namespace hsm::io {

using geometry::Joint;
using geometry::kJointCount;
using geometry::Skeleton;
using geometry::SkeletonSequence;

namespace {

struct JointOfUser {
  int joint = 0;
  int user = 0;
  std::string_view prefix;  // the child frame's path before `<joint>_<N>`, without slashes
};

// `<joint>_<N>` as the last path component of a child frame, or nothing.
std::optional<JointOfUser> ParseJointFrame(std::string_view child) {
  std::string_view prefix;
  const size_t slash = child.rfind('/');
  if (slash != std::string_view::npos) {
    prefix = child.substr(0, slash);
    child.remove_prefix(slash + 1);
    while (!prefix.empty() && prefix.front() == '/') prefix.remove_prefix(1);
  }
  const size_t us = child.rfind('_');
  if (us == std::string_view::npos || us + 1 >= child.size() || child.size() - us > 7)
    return std::nullopt;
  int user = 0;
  for (size_t i = us + 1; i < child.size(); ++i) {
    if (child[i] < '0' || child[i] > '9') return std::nullopt;
    user = 10 * user + (child[i] - '0');
  }
  const std::string_view name = child.substr(0, us);
  for (int j = 0; j < kJointCount; ++j)
    if (geometry::JointName(static_cast<Joint>(j)) == name) return JointOfUser{j, user, prefix};
  return std::nullopt;
}

bool IsOpticalFrame(std::string_view frame) { return frame.ends_with("_optical_frame"); }

// A translation (metres) in the parent's axes as NITE's x right, y up, z forward in mm (REP 103:
// optical frames x right, y down, z forward; body frames x forward, y left, z up).
Eigen::Vector3d ModelPosition(const std::array<double, 3>& t, bool optical) {
  if (optical) return 1000.0 * Eigen::Vector3d(t[0], -t[1], t[2]);
  return 1000.0 * Eigen::Vector3d(-t[1], t[2], t[0]);
}

}  // namespace

struct TransformSkeletons::Track {
  struct JointSample {
    double stamp;
    int joint;
    Eigen::Vector3d position_mm;
    int topic;     // index into topics_
    long message;  // of the topic
  };
  int user = 0;
  std::string prefix;  // a tf_prefix: one tracker of several
  std::string parent;
  bool optical = false;
  std::vector<JointSample> samples;  // in the bag's order (freed once grouped)
  std::vector<Skeleton> frames;
  std::vector<double> stamps;
  double period = 0;  // the tracker's frame period (0: not measured)
};

TransformSkeletons::TransformSkeletons(std::string path) : path_(std::move(path)) {}
TransformSkeletons::~TransformSkeletons() = default;

TransformSkeletons::Track& TransformSkeletons::TrackOf(int user, std::string_view prefix,
                                                       const std::string& parent,
                                                       const std::string& topic, long message) {
  for (Track& t : tracks_) {
    if (t.user != user || t.prefix != prefix) continue;
    HSM_CHECK(t.parent == parent, DataError, Where(topic, message), ": user ", user,
              "'s joints are in frame '", parent, "', the track's earlier ones in '", t.parent,
              "' (every joint of a track must have one parent frame)");
    return t;
  }
  Track& t = tracks_.emplace_back();
  t.user = user;
  t.prefix = prefix;
  t.parent = parent;
  t.optical = IsOpticalFrame(parent);
  return t;
}

std::string TransformSkeletons::Where(const std::string& topic, long message) const {
  return internal::Concat(path_, ": topic ", topic, " message ", message);
}

bool TransformSkeletons::Add(const BagTransform& tf, const std::string& topic, long message) {
  const std::optional<JointOfUser> j = ParseJointFrame(tf.child);
  if (!j) {
    if (other_children_.size() < 8 && std::find(other_children_.begin(), other_children_.end(),
                                                tf.child) == other_children_.end())
      other_children_.push_back(tf.child);
    return false;
  }
  for (double v : tf.translation)
    HSM_CHECK(std::isfinite(v), DataError, Where(topic, message), ": joint frame '", tf.child,
              "' has a non-finite translation");
  HSM_CHECK(std::isfinite(tf.stamp) && tf.stamp > 0, DataError, Where(topic, message),
            ": joint frame '", tf.child, "' has stamp ", tf.stamp,
            " (a zero stamp is unset: the tracker's frames have no time)");
  Track& t = TrackOf(j->user, j->prefix, tf.parent, topic, message);
  if ((++samples_ & 65535) == 0)
    CheckMemory(
        internal::Concat("reading the skeletons of ", path_, " (", samples_, " joints so far)"));
  const auto it = std::find(topics_.begin(), topics_.end(), topic);  // a bag has a few
  const int k = static_cast<int>(it - topics_.begin());
  if (it == topics_.end()) topics_.push_back(topic);
  t.samples.push_back({tf.stamp, j->joint, ModelPosition(tf.translation, t.optical), k, message});
  return true;
}

namespace {

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

void TransformSkeletons::GroupFrames(Track* t) {
  // The frame period: the median over joints of the median interval of a joint's stamps.
  std::array<std::vector<double>, kJointCount> stamps;
  for (const auto& s : t->samples) stamps[s.joint].push_back(s.stamp);
  std::vector<double> periods;
  for (auto& st : stamps) {
    std::sort(st.begin(), st.end());
    std::vector<double> d;
    for (size_t i = 1; i < st.size(); ++i)
      if (st[i] > st[i - 1]) d.push_back(st[i] - st[i - 1]);
    if (!d.empty()) periods.push_back(Median(std::move(d)));
  }
  t->period = periods.empty() ? 0 : Median(periods);
  const double half_period =
      periods.empty() ? std::numeric_limits<double>::infinity() : t->period / 2;

  std::array<bool, kJointCount> have{};
  int joints = 0;
  Skeleton frame;
  double t0 = 0;
  const Track::JointSample* first = nullptr;
  auto end_frame = [&] {
    if (joints == kJointCount) {
      t->frames.push_back(frame);
      t->stamps.push_back(t0);
    } else if (joints > 0 && dropped_++ == 0) {
      first_dropped_ = Where(topics_[first->topic], first->message);
    }
    have.fill(false);
    joints = 0;
  };
  for (const auto& s : t->samples) {
    if (joints > 0 && have[s.joint]) {
      ++split_by_repeat_;
      end_frame();
    } else if (joints > 0 && std::abs(s.stamp - t0) > half_period) {
      ++split_by_time_;
      end_frame();
    }
    if (joints == 0) {
      t0 = s.stamp;
      first = &s;
      frame = Skeleton();
    }
    frame.position_mm[s.joint] = s.position_mm;
    have[s.joint] = true;
    ++joints;
  }
  end_frame();
  std::vector<Track::JointSample>().swap(t->samples);
}

std::string TransformSkeletons::PeriodText() const {
  for (const Track& t : tracks_)
    if (t.period > 0) return internal::Concat("; frame period ", t.period, " s");
  return "";
}

std::vector<SkeletonSequence> TransformSkeletons::Finish(SkeletonReadStats* stats) {
  for (Track& t : tracks_) GroupFrames(&t);
  if (tracks_.empty()) {
    std::string seen;
    for (const std::string& c : other_children_) seen += (seen.empty() ? "" : ", ") + c;
    throw DataError(path_ +
                    ": no skeleton joint frames in its transform topics (child frames "
                    "<joint>_<user>, e.g. head_1 ... right_foot_1 as openni_tracker publishes); "
                    "child frames seen: " +
                    (seen.empty() ? "none" : seen));
  }
  const std::string stem = std::filesystem::path(path_).stem().string();
  std::vector<SkeletonSequence> out;
  long kept = 0, duplicates = 0;
  for (Track& t : tracks_) {
    if (t.frames.empty()) continue;
    std::vector<size_t> order(t.frames.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return t.stamps[a] < t.stamps[b]; });
    std::string id = stem + "_";
    for (char c : t.prefix) id += c == '/' ? '_' : c;
    if (!t.prefix.empty()) id += '_';
    id += "user" + std::to_string(t.user);
    // A gap of more than a second and ten frame periods ends a sequence: tracking was lost, and
    // the tracker may give the user number to the next person it finds.
    const double max_gap = std::max(1.0, 10 * t.period);
    SkeletonSequence* s = nullptr;
    int part = 0;
    double previous = 0;
    for (size_t k : order) {
      const double stamp = t.stamps[k];
      if (s && stamp == previous) {  // the same frame again (sent twice)
        ++duplicates;
        continue;
      }
      if (!s || stamp - previous > max_gap) {
        s = &out.emplace_back();
        s->id = ++part == 1 ? id : id + "_part" + std::to_string(part);
        s->source = path_;
        s->t0_s = stamp;
      }
      s->frames.push_back(std::move(t.frames[k]));
      s->time_s.push_back(stamp - s->t0_s);
      s->frame_number.push_back(static_cast<long>(k));
      previous = stamp;
      ++kept;
    }
    std::vector<Skeleton>().swap(t.frames);
  }
  HSM_CHECK(!out.empty(), DataError, path_,
            ": its skeleton joint frames make no whole frame: ", dropped_, " frames lack a joint (",
            split_by_repeat_, " ended by a joint that came again, ", split_by_time_,
            " by a stamp more than half the frame period from the frame's first", PeriodText(),
            ")");
  auto warn = [&](const std::string& w) {
    if (stats)
      stats->warnings.push_back(w);
    else
      LogWarning(w);
  };
  if (dropped_ > 0)
    warn(internal::Concat(path_, ": ", dropped_, " partial skeleton frame",
                          dropped_ == 1 ? "" : "s",
                          " dropped (a joint missing before the tracker's next frame; the first "
                          "from ",
                          first_dropped_, ")"));
  if (duplicates > 0)
    warn(internal::Concat(path_, ": ", duplicates, " skeleton frame", duplicates == 1 ? "" : "s",
                          " sent again with the same stamp (a second transform topic, or the "
                          "tracker repeating itself) kept once"));
  if (stats) {
    stats->frames_read += kept;
    stats->frames_dropped += dropped_ + duplicates;
  }
  return out;
}

std::vector<SkeletonSequence> ReadBagSkeletons(const std::string& path, SkeletonReadStats* stats) {
  const std::shared_ptr<RosBag> bag = RosBag::Open(path, BagMessages::kTransforms);
  TransformSkeletons skeletons(path);
  bool any_topic = false;
  for (const BagTopic& topic : bag->topics()) {
    if (!IsTransformType(topic.type)) continue;
    any_topic = true;
    for (long i = 0; i < topic.messages; ++i) {
      for (const BagTransform& t : bag->Transforms(topic, i)) skeletons.Add(t, topic.name, i);
    }
  }
  HSM_CHECK(any_topic, DataError, path,
            ": no transform topic (tf2_msgs/TFMessage or tf/tfMessage), where skeleton trackers "
            "publish their joints; the bag has ",
            bag->TopicList());
  return skeletons.Finish(stats);
}

}  // namespace hsm::io
