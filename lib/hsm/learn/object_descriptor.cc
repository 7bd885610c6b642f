#include "hsm/learn/object_descriptor.h"

#include <Eigen/Eigenvalues>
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
  if (layers < 1 || layers > 2) throw ConfigError("recognition.layers must be 1 or 2");
  if (layer2_pool < 1 || layer2_group < 1 || layer2_dims < 1 || layer2_atoms < 1) {
    throw ConfigError(
        "recognition.layer2_pool, layer2_group, layer2_dims and layer2_atoms must be >= 1");
  }
  if (layer2_dims > layer2_group * layer2_group * coding.atoms) {
    throw ConfigError("recognition.layer2_dims must be at most layer2_group^2 x atoms");
  }
  if (coding.nonzeros > layer2_atoms) {
    throw ConfigError("recognition.nonzeros must be at most layer2_atoms");
  }
}

Json ObjectDescriptorOptions::ToJson() const {
  return {{"maps", maps.ToJson()},
          {"coding", coding.ToJson()},
          {"patch_px", patch_px},
          {"patch_step", patch_step},
          {"pyramid_levels", pyramid_levels},
          {"patches_per_view", patches_per_view},
          {"layers", layers},
          {"layer2_pool", layer2_pool},
          {"layer2_group", layer2_group},
          {"layer2_dims", layer2_dims},
          {"layer2_atoms", layer2_atoms}};
}

ObjectDescriptorOptions ObjectDescriptorOptions::FromJson(const Json& j) {
  ObjectDescriptorOptions o;
  if (j.contains("maps")) o.maps = perception::ObjectChannelOptions::FromJson(j.at("maps"));
  if (j.contains("coding")) o.coding = SparseCodingOptions::FromJson(j.at("coding"));
  o.patch_px = j.value("patch_px", o.patch_px);
  o.patch_step = j.value("patch_step", o.patch_step);
  o.pyramid_levels = j.value("pyramid_levels", o.pyramid_levels);
  o.patches_per_view = j.value("patches_per_view", o.patches_per_view);
  o.layers = j.value("layers", o.layers);
  o.layer2_pool = j.value("layer2_pool", o.layer2_pool);
  o.layer2_group = j.value("layer2_group", o.layer2_group);
  o.layer2_dims = j.value("layer2_dims", o.layer2_dims);
  o.layer2_atoms = j.value("layer2_atoms", o.layer2_atoms);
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

namespace {

// The matrices' columns side by side (each part is released as it is copied); `rows` for none.
Eigen::MatrixXf StackColumns(std::vector<Eigen::MatrixXf>* parts, Eigen::Index rows) {
  Eigen::Index n = 0;
  for (const auto& m : *parts) n += m.cols();
  Eigen::MatrixXf x(parts->empty() ? rows : parts->front().rows(), n);
  n = 0;
  for (auto& m : *parts) {
    x.middleCols(n, m.cols()) = m;
    n += m.cols();
    m.resize(0, 0);
  }
  return x;
}

// Codes every column of x over dict (OMP with `nonzeros` atoms) and max-pools |s| (eq. 2.10)
// into out: cells(i, cell) calls cell(offset) for each cell of `out` (atoms() values from
// offset) that column i pools into. DataError when x's rows are not the dictionary's size.
template <typename Cells>
void CodeAndMaxPool(const Dictionary& dict, const Eigen::MatrixXf& x, int nonzeros,
                    std::vector<float>* out, Cells cells) {
  if (x.cols() == 0) return;
  HSM_CHECK(x.rows() == dict.dim(), DataError, "object descriptor: signals of ", x.rows(),
            " values for a dictionary of ", dict.dim());
  const Eigen::MatrixXf btx = dict.basis().transpose() * x;
  std::vector<float> s(static_cast<size_t>(dict.atoms()));
  OmpWorkspace ws;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    dict.EncodeCorrelations(btx.col(i).data(), nonzeros, s.data(), &ws);
    cells(i, [&](size_t offset) {
      float* cell = out->data() + offset;
      for (int j : ws.chosen) cell[j] = std::max(cell[j], std::abs(s[j]));
    });
  }
}

}  // namespace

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
                           int max_signals, std::vector<int>* positions, int* grid_w, int* grid_h) {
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
  const int gw = map.width >= side ? (map.width - side) / step + 1 : 0;
  const int gh = map.height >= side ? (map.height - side) / step + 1 : 0;
  if (grid_w) *grid_w = gw;
  if (grid_h) *grid_h = gh;
  if (positions) {
    positions->clear();
    for (const auto& [x0, y0] : at) positions->push_back(x0 / step + (y0 / step) * gw);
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
  const int total =
      LearningSteps(static_cast<int>(views.size()), static_cast<int>(channels.size()), o.layers);
  std::vector<std::vector<Eigen::MatrixXf>> signals(channels.size());
  for (size_t v = 0; v < views.size(); ++v) {
    for (size_t c = 0; c < channels.size(); ++c) {
      const auto map = ObjectChannelMap(*views[v], channels[c], o.maps, names[v]);
      signals[c].push_back(MapSignals(map, channels[c], o, nullptr, o.patches_per_view));
    }
    if (progress) progress(static_cast<int>(v) + 1, total);
  }
  for (size_t c = 0; c < channels.size(); ++c) {
    const Eigen::MatrixXf x = StackColumns(&signals[c], 0);
    SparseCodingOptions co = o.coding;
    co.seed = o.coding.seed + c;
    d.dictionaries_.push_back(Dictionary::Learn(x, co));
    if (progress) progress(static_cast<int>(views.size() + c) + 1, total);
  }
  if (o.layers == 2) {
    d.LearnSecondLayer(views, names, progress, static_cast<int>(views.size() + channels.size()),
                       total);
  }
  return d;
}

int LearningSteps(int views, int channels, int layers) { return layers * (views + channels); }

void ObjectDescriptor::LearnSecondLayer(std::span<const io::PointCloud* const> views,
                                        std::span<const std::string> names,
                                        const std::function<void(int, int)>& progress, int done,
                                        int total) {
  const ObjectDescriptorOptions& o = options_;
  std::vector<std::vector<Eigen::MatrixXf>> grouped(channels_.size());
  for (size_t v = 0; v < views.size(); ++v) {
    for (size_t c = 0; c < channels_.size(); ++c) {
      const auto map = ObjectChannelMap(*views[v], channels_[c], o.maps, names[v]);
      Eigen::MatrixXf g = GroupedFirstLayer(map, channels_[c], nullptr);
      if (g.cols() > o.patches_per_view) {  // evenly spaced, as the first layer samples
        Eigen::MatrixXf kept(g.rows(), o.patches_per_view);
        for (int i = 0; i < o.patches_per_view; ++i) {
          kept.col(i) = g.col(static_cast<Eigen::Index>(i) * g.cols() / o.patches_per_view);
        }
        g.swap(kept);
      }
      grouped[c].push_back(std::move(g));
    }
    if (progress) progress(done + static_cast<int>(v) + 1, total);
  }
  layer2_.clear();
  for (size_t c = 0; c < channels_.size(); ++c) {
    const Eigen::Index dim =
        static_cast<Eigen::Index>(o.layer2_group) * o.layer2_group * dictionaries_[c].atoms();
    Eigen::MatrixXf x = StackColumns(&grouped[c], dim);
    HSM_CHECK(x.cols() > o.layer2_dims, DataError, "object descriptor: ", x.cols(),
              " second-layer signals of ", ObjectChannelName(channels_[c]), " for ", o.layer2_dims,
              " components");
    Layer2 l;
    l.mean = x.rowwise().mean();
    x.colwise() -= l.mean;
    // The principal axes from an even subsample of at most 5,000 signals (the covariance of
    // 1,024 values needs no more).
    const Eigen::Index m = std::min<Eigen::Index>(x.cols(), 5000);
    Eigen::MatrixXd sub(dim, m);
    for (Eigen::Index i = 0; i < m; ++i) sub.col(i) = x.col(i * x.cols() / m).cast<double>();
    const Eigen::MatrixXd cov = sub * sub.transpose() / static_cast<double>(m);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cov);
    l.projection =
        es.eigenvectors().rightCols(o.layer2_dims).rowwise().reverse().transpose().cast<float>();
    const Eigen::MatrixXf y = l.projection * x;
    SparseCodingOptions co = o.coding;
    co.atoms = o.layer2_atoms;
    co.seed = o.coding.seed + 100 + c;
    l.dictionary = Dictionary::Learn(y, co);
    layer2_.push_back(std::move(l));
    if (progress) progress(done + static_cast<int>(views.size() + c) + 1, total);
  }
}

size_t ObjectDescriptor::Index(ObjectChannel c) const {
  for (size_t i = 0; i < channels_.size(); ++i) {
    if (channels_[i] == c) return i;
  }
  throw ConfigError("object descriptor: no " + std::string(ObjectChannelName(c)) +
                    " dictionary in this model");
}

const Dictionary& ObjectDescriptor::dictionary(ObjectChannel c) const {
  return dictionaries_[Index(c)];
}

int ObjectDescriptor::BlockSize() const {
  int cells = 0;
  for (int l = 0; l < options_.pyramid_levels; ++l) cells += (1 << l) * (1 << l);
  return cells * (options_.layers == 2 ? options_.layer2_atoms : options_.coding.atoms);
}

std::vector<float> ObjectDescriptor::PooledFirstLayer(const perception::ChannelMap& map,
                                                      ObjectChannel c, int* w, int* h) const {
  const Dictionary& dict = dictionary(c);
  std::vector<int> at;
  int gw = 0, gh = 0;
  const Eigen::MatrixXf x = MapSignals(map, c, options_, nullptr, 0, &at, &gw, &gh);
  // Windows of layer2_pool positions, fewer when that would leave under 12 cells across.
  const int pool = std::max(1, std::min(options_.layer2_pool, std::max(gw, gh) / 12));
  *w = (gw + pool - 1) / pool;
  *h = (gh + pool - 1) / pool;
  const size_t k = static_cast<size_t>(dict.atoms());
  std::vector<float> out(static_cast<size_t>(*w) * *h * k, 0.0f);
  CodeAndMaxPool(dict, x, options_.coding.nonzeros, &out, [&](Eigen::Index i, auto&& cell) {
    const int px = (at[i] % gw) / pool, py = (at[i] / gw) / pool;
    cell((static_cast<size_t>(py) * *w + px) * k);
  });
  return out;
}

Eigen::MatrixXf ObjectDescriptor::GroupedFirstLayer(const perception::ChannelMap& map,
                                                    ObjectChannel c,
                                                    std::vector<float>* centres) const {
  int w = 0, h = 0;
  const std::vector<float> pooled = PooledFirstLayer(map, c, &w, &h);
  const int g = options_.layer2_group, k = dictionary(c).atoms();
  // Windows of g x g pooled cells at stride 1 (one window, zero-padded, on a smaller grid);
  // windows without a code are left out.
  std::vector<std::pair<int, int>> at;
  for (int y = 0; y <= std::max(0, h - g); ++y) {
    for (int x = 0; x <= std::max(0, w - g); ++x) {
      bool any = false;
      for (int dy = 0; dy < g && !any && y + dy < h; ++dy) {
        for (int dx = 0; dx < g && !any && x + dx < w; ++dx) {
          const float* cell = &pooled[(static_cast<size_t>(y + dy) * w + x + dx) * k];
          any = std::any_of(cell, cell + k, [](float v) { return v != 0; });
        }
      }
      if (any) at.emplace_back(x, y);
    }
  }
  Eigen::MatrixXf out = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(g) * g * k,
                                              static_cast<Eigen::Index>(at.size()));
  if (centres) centres->resize(2 * at.size());
  for (size_t i = 0; i < at.size(); ++i) {
    const auto [x0, y0] = at[i];
    for (int dy = 0; dy < g && y0 + dy < h; ++dy) {
      for (int dx = 0; dx < g && x0 + dx < w; ++dx) {
        const float* cell = &pooled[(static_cast<size_t>(y0 + dy) * w + x0 + dx) * k];
        std::copy(
            cell, cell + k,
            out.col(static_cast<Eigen::Index>(i)).data() + (static_cast<size_t>(dy) * g + dx) * k);
      }
    }
    if (centres) {
      (*centres)[2 * i] = (x0 + 0.5f * std::min(g, w)) / static_cast<float>(w);
      (*centres)[2 * i + 1] = (y0 + 0.5f * std::min(g, h)) / static_cast<float>(h);
    }
  }
  return out;
}

Eigen::MatrixXf ObjectDescriptor::SecondLayerSignals(const perception::ChannelMap& map,
                                                     ObjectChannel c,
                                                     std::vector<float>* centres) const {
  HSM_CHECK(layer2_.size() == channels_.size(), ConfigError,
            "object descriptor: no second layer in this model");
  const Layer2& l = layer2_[Index(c)];
  Eigen::MatrixXf x = GroupedFirstLayer(map, c, centres);
  x.colwise() -= l.mean;
  return l.projection * x;
}

std::vector<float> ObjectDescriptor::Pool(const perception::ChannelMap& map,
                                          ObjectChannel c) const {
  std::vector<float> centres;
  if (options_.layers == 2) {
    const Eigen::MatrixXf y = SecondLayerSignals(map, c, &centres);
    return PyramidPool(layer2_[Index(c)].dictionary, y, centres);
  }
  const Eigen::MatrixXf x = MapSignals(map, c, options_, &centres);
  return PyramidPool(dictionary(c), x, centres);
}

std::vector<float> ObjectDescriptor::PyramidPool(const Dictionary& dict, const Eigen::MatrixXf& x,
                                                 const std::vector<float>& centres) const {
  std::vector<float> out(static_cast<size_t>(BlockSize()), 0.0f);
  const size_t k = static_cast<size_t>(dict.atoms());
  CodeAndMaxPool(dict, x, options_.coding.nonzeros, &out, [&](Eigen::Index i, auto&& cell) {
    // The signal's cell at every pyramid level.
    const float cx = centres[2 * i], cy = centres[2 * i + 1];
    size_t base = 0;
    for (int l = 0; l < options_.pyramid_levels; ++l) {
      const int n = 1 << l;
      const int gx = std::min(n - 1, static_cast<int>(cx * n));
      const int gy = std::min(n - 1, static_cast<int>(cy * n));
      cell((base + static_cast<size_t>(gy) * n + gx) * k);
      base += static_cast<size_t>(n) * n;
    }
  });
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
  if (!layer2_.empty()) {
    j["layer2"] = Json::array();
    for (const Layer2& l : layer2_) {
      const Eigen::MatrixXf rows = l.projection.transpose();  // column-major: row after row
      j["layer2"].push_back(
          {{"mean", std::vector<float>(l.mean.data(), l.mean.data() + l.mean.size())},
           {"projection", std::vector<float>(rows.data(), rows.data() + rows.size())},
           {"dictionary", l.dictionary.ToJson()}});
    }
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
  if (d.options_.layers == 2) {
    const Json& layers = j.at("layer2");
    HSM_CHECK(layers.size() == d.channels_.size(), DataError,
              "object descriptor: one second layer per channel expected");
    const int dims = d.options_.layer2_dims;
    const int in = d.options_.layer2_group * d.options_.layer2_group * d.options_.coding.atoms;
    for (const auto& lj : layers) {
      Layer2 l;
      const auto mean = lj.at("mean").get<std::vector<float>>();
      const auto proj = lj.at("projection").get<std::vector<float>>();
      HSM_CHECK(static_cast<int>(mean.size()) == in &&
                    proj.size() == static_cast<size_t>(dims) * static_cast<size_t>(in),
                DataError, "object descriptor: a second layer of the wrong size");
      l.mean = Eigen::Map<const Eigen::VectorXf>(mean.data(), in);
      l.projection = Eigen::Map<const Eigen::MatrixXf>(proj.data(), in, dims).transpose();
      l.dictionary = Dictionary::FromJson(lj.at("dictionary"));
      HSM_CHECK(l.dictionary.dim() == dims && l.dictionary.atoms() == d.options_.layer2_atoms,
                DataError, "object descriptor: a second-layer dictionary of the wrong size");
      d.layer2_.push_back(std::move(l));
    }
  }
  return d;
}

}  // namespace hsm::learn
