#include "hsm/learn/object_descriptor.h"

#include <algorithm>
#include <cmath>

#include "hsm/core/error.h"

namespace hsm::learn {

std::string_view ObjectChannelName(ObjectChannel c) {
  switch (c) {
    case ObjectChannel::kSpin:
      return "hssd";
    case ObjectChannel::kDepth:
      return "depth";
    case ObjectChannel::kIntensity:
      return "intensity";
  }
  return "?";
}

ObjectChannel ParseObjectChannel(std::string_view s) {
  for (auto c : {ObjectChannel::kSpin, ObjectChannel::kDepth, ObjectChannel::kIntensity}) {
    if (s == ObjectChannelName(c)) return c;
  }
  throw ConfigError("unknown object descriptor '" + std::string(s) +
                    "' (expected hssd, depth or intensity)");
}

void ObjectDescriptorOptions::Check() const {
  maps.Check();
  coding.Check();
  if (patch_px < 1 || patch_px > maps.image_px) {
    throw ConfigError("recognition.patch_px must be in [1, image_px]");
  }
  if (patch_step < 1) throw ConfigError("recognition.patch_step must be >= 1");
  if (pyramid_levels < 1 || pyramid_levels > 4) {
    throw ConfigError("recognition.pyramid_levels must be in [1, 4]");
  }
  if (patches_per_view < 1) throw ConfigError("recognition.patches_per_view must be >= 1");
}

Json ObjectDescriptorOptions::ToJson() const {
  return {{"maps", maps.ToJson()},
          {"coding", coding.ToJson()},
          {"patch_px", patch_px},
          {"patch_step", patch_step},
          {"pyramid_levels", pyramid_levels},
          {"patches_per_view", patches_per_view}};
}

ObjectDescriptorOptions ObjectDescriptorOptions::FromJson(const Json& j) {
  ObjectDescriptorOptions o;
  if (j.contains("maps")) o.maps = perception::ObjectChannelOptions::FromJson(j.at("maps"));
  if (j.contains("coding")) o.coding = SparseCodingOptions::FromJson(j.at("coding"));
  o.patch_px = j.value("patch_px", o.patch_px);
  o.patch_step = j.value("patch_step", o.patch_step);
  o.pyramid_levels = j.value("pyramid_levels", o.pyramid_levels);
  o.patches_per_view = j.value("patches_per_view", o.patches_per_view);
  o.Check();
  return o;
}

void ScaleToUnitLength(std::vector<float>* v) {
  double n = 0;
  for (float x : *v) n += static_cast<double>(x) * x;
  if (n > 0) {
    const float inv = static_cast<float>(1 / std::sqrt(n));
    for (float& x : *v) x *= inv;
  }
}

perception::ChannelMap ObjectChannelMap(const io::PointCloud& view, ObjectChannel c,
                                        const perception::ObjectChannelOptions& o,
                                        const std::string& name) {
  switch (c) {
    case ObjectChannel::kSpin:
      return perception::SpinMap(view, o, name);
    case ObjectChannel::kDepth:
      return perception::DepthMap(view, o, name);
    case ObjectChannel::kIntensity:
      return perception::IntensityMap(view, o, name);
  }
  throw ConfigError("unknown object channel");
}

Eigen::MatrixXf MapSignals(const perception::ChannelMap& map, ObjectChannel c,
                           const ObjectDescriptorOptions& o, std::vector<float>* centres,
                           int max_signals) {
  // Signal origins (top-left cell) and their size in cells.
  const int side = c == ObjectChannel::kSpin ? 1 : o.patch_px;
  const int step = c == ObjectChannel::kSpin ? 1 : o.patch_step;
  std::vector<std::pair<int, int>> at;
  for (int y = 0; y + side <= map.height; y += step) {
    for (int x = 0; x + side <= map.width; x += step) {
      bool ok = true;
      for (int dy = 0; dy < side && ok; ++dy) {
        for (int dx = 0; dx < side && ok; ++dx) {
          ok = map.valid[static_cast<size_t>(y + dy) * map.width + x + dx] != 0;
        }
      }
      if (ok) at.emplace_back(x, y);
    }
  }
  if (max_signals > 0 && static_cast<int>(at.size()) > max_signals) {
    std::vector<std::pair<int, int>> kept(max_signals);
    for (int i = 0; i < max_signals; ++i) {
      kept[i] = at[static_cast<size_t>(i) * at.size() / max_signals];
    }
    at.swap(kept);
  }
  const int d = side * side * map.depth;
  Eigen::MatrixXf x(d, static_cast<Eigen::Index>(at.size()));
  if (centres) centres->resize(2 * at.size());
  for (size_t k = 0; k < at.size(); ++k) {
    float* col = x.col(static_cast<Eigen::Index>(k)).data();
    const auto [x0, y0] = at[k];
    for (int dy = 0; dy < side; ++dy) {
      const float* src = map.cell(x0, y0 + dy);
      std::copy(src, src + static_cast<size_t>(side) * map.depth,
                col + static_cast<size_t>(dy) * side * map.depth);
    }
    if (centres) {
      (*centres)[2 * k] = (x0 + 0.5f * side) / static_cast<float>(map.width);
      (*centres)[2 * k + 1] = (y0 + 0.5f * side) / static_cast<float>(map.height);
    }
  }
  return x;
}

ObjectDescriptor ObjectDescriptor::Learn(std::span<const io::PointCloud* const> views,
                                         std::span<const std::string> names,
                                         const std::vector<ObjectChannel>& channels,
                                         const ObjectDescriptorOptions& o,
                                         const std::function<void(int, int)>& progress) {
  o.Check();
  if (views.empty()) throw DataError("object descriptor: no views to learn from");
  if (channels.empty()) throw ConfigError("object descriptor: no channel");
  ObjectDescriptor d;
  d.options_ = o;
  d.channels_ = channels;
  const int total = static_cast<int>(views.size()) + static_cast<int>(channels.size());
  std::vector<std::vector<Eigen::MatrixXf>> signals(channels.size());
  for (size_t v = 0; v < views.size(); ++v) {
    for (size_t c = 0; c < channels.size(); ++c) {
      const auto map = ObjectChannelMap(*views[v], channels[c], o.maps, names[v]);
      signals[c].push_back(MapSignals(map, channels[c], o, nullptr, o.patches_per_view));
    }
    if (progress) progress(static_cast<int>(v) + 1, total);
  }
  for (size_t c = 0; c < channels.size(); ++c) {
    Eigen::Index n = 0;
    for (const auto& m : signals[c]) n += m.cols();
    Eigen::MatrixXf x(signals[c].front().rows(), n);
    n = 0;
    for (auto& m : signals[c]) {
      x.middleCols(n, m.cols()) = m;
      n += m.cols();
      m.resize(0, 0);
    }
    SparseCodingOptions co = o.coding;
    co.seed = o.coding.seed + c;
    d.dictionaries_.push_back(Dictionary::Learn(x, co));
    if (progress) progress(static_cast<int>(views.size() + c) + 1, total);
  }
  return d;
}

const Dictionary& ObjectDescriptor::dictionary(ObjectChannel c) const {
  for (size_t i = 0; i < channels_.size(); ++i) {
    if (channels_[i] == c) return dictionaries_[i];
  }
  throw ConfigError("object descriptor: no " + std::string(ObjectChannelName(c)) +
                    " dictionary in this model");
}

int ObjectDescriptor::BlockSize() const {
  int cells = 0;
  for (int l = 0; l < options_.pyramid_levels; ++l) cells += (1 << l) * (1 << l);
  return cells * options_.coding.atoms;
}

std::vector<float> ObjectDescriptor::Pool(const perception::ChannelMap& map,
                                          ObjectChannel c) const {
  const Dictionary& dict = dictionary(c);
  std::vector<float> centres;
  const Eigen::MatrixXf x = MapSignals(map, c, options_, &centres);
  std::vector<float> out(static_cast<size_t>(BlockSize()), 0.0f);
  if (x.cols() == 0) return out;
  if (x.rows() != dict.dim()) {
    throw DataError("object descriptor: signals of " + std::to_string(x.rows()) +
                    " values for a dictionary of " + std::to_string(dict.dim()));
  }
  const int k = dict.atoms();
  const Eigen::MatrixXf btx = dict.basis().transpose() * x;
  std::vector<float> s(static_cast<size_t>(k));
  OmpWorkspace ws;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    dict.EncodeCorrelations(btx.col(i).data(), options_.coding.nonzeros, s.data(), &ws);
    // Max pooling (eq. 2.10) into the signal's cell at every pyramid level.
    const float cx = centres[2 * i], cy = centres[2 * i + 1];
    size_t base = 0;
    for (int l = 0; l < options_.pyramid_levels; ++l) {
      const int n = 1 << l;
      const int gx = std::min(n - 1, static_cast<int>(cx * n));
      const int gy = std::min(n - 1, static_cast<int>(cy * n));
      float* cell = &out[(base + static_cast<size_t>(gy) * n + gx) * k];
      for (int j : ws.chosen) cell[j] = std::max(cell[j], std::abs(s[j]));
      base += static_cast<size_t>(n) * n;
    }
  }
  ScaleToUnitLength(&out);
  return out;
}

std::vector<float> ObjectDescriptor::Block(const io::PointCloud& view, ObjectChannel c,
                                           const std::string& name) const {
  return Pool(ObjectChannelMap(view, c, options_.maps, name), c);
}

std::vector<float> ObjectDescriptor::Compute(const io::PointCloud& view,
                                             const std::string& name) const {
  std::vector<float> out;
  out.reserve(static_cast<size_t>(BlockSize()) * channels_.size());
  for (ObjectChannel c : channels_) {
    const auto b = Block(view, c, name);
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

Json ObjectDescriptor::ToJson() const {
  Json j = JsonHeader("object-descriptor", 1);
  j["options"] = options_.ToJson();
  j["channels"] = Json::array();
  j["dictionaries"] = Json::array();
  for (size_t i = 0; i < channels_.size(); ++i) {
    j["channels"].push_back(ObjectChannelName(channels_[i]));
    j["dictionaries"].push_back(dictionaries_[i].ToJson());
  }
  return j;
}

ObjectDescriptor ObjectDescriptor::FromJson(const Json& j) {
  CheckJsonFormat(j, "object-descriptor", 1, "object descriptor");
  ObjectDescriptor d;
  d.options_ = ObjectDescriptorOptions::FromJson(j.at("options"));
  for (const auto& c : j.at("channels")) {
    d.channels_.push_back(ParseObjectChannel(c.get<std::string>()));
  }
  for (const auto& dj : j.at("dictionaries")) d.dictionaries_.push_back(Dictionary::FromJson(dj));
  if (d.channels_.size() != d.dictionaries_.size()) {
    throw DataError("object descriptor: one dictionary per channel expected");
  }
  for (const auto& dict : d.dictionaries_) {
    if (dict.atoms() != d.options_.coding.atoms) {
      throw DataError("object descriptor: a dictionary's atoms differ from its options");
    }
  }
  return d;
}

}  // namespace hsm::learn
