#include "hsm/eval/object_recognition.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <regex>
#include <set>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/eval/object_eval.h"
#include "hsm/eval/report.h"
#include "hsm/io/mesh.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/io/washington_crop.h"
#include "hsm/learn/cross_validation.h"
#include "hsm/learn/parallel.h"
#include "hsm/perception/object_channels.h"
#include "hsm/sim/rgbd_render.h"
#include "hsm/sim/seeds.h"

namespace hsm::eval {

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void FinishSet(RecognitionSet* s) {
  std::set<std::string> cats;
  for (const auto& v : s->views) cats.insert(v.category);
  s->categories.assign(cats.begin(), cats.end());
}

}  // namespace

std::vector<int> RecognitionSet::Labels() const {
  std::vector<int> y;
  y.reserve(views.size());
  for (const auto& v : views) {
    const auto it = std::lower_bound(categories.begin(), categories.end(), v.category);
    HSM_CHECK(it != categories.end() && *it == v.category, DataError, v.name,
              ": category not in the set's list");
    y.push_back(static_cast<int>(it - categories.begin()));
  }
  return y;
}

RecognitionSet LoadWashingtonSet(const std::string& root,
                                 const std::function<void(int, int)>& progress) {
  const auto prefixes = io::FindWashingtonViews(root);
  RecognitionSet s;
  s.title = std::filesystem::path(root).filename().string();
  s.views.resize(prefixes.size());
  for (size_t i = 0; i < prefixes.size(); ++i) {
    io::WashingtonView w = io::ReadWashingtonView(prefixes[i]);
    RecognitionView& v = s.views[i];
    v.name = prefixes[i] + "depthcrop.png";
    v.category = w.category;
    v.group = w.instance;
    v.cloud = std::move(w.cloud);
    if (progress) progress(static_cast<int>(i) + 1, static_cast<int>(prefixes.size()));
  }
  FinishSet(&s);
  return s;
}

RecognitionSet LoadMosdShapeSet(const std::string& dir, int margin_px,
                                const std::function<void(int, int)>& progress) {
  HSM_CHECK(std::filesystem::is_directory(dir), DataError, dir, ": not a folder");
  HSM_CHECK(margin_px >= 0, ConfigError, "the crop margin must be >= 0 pixels");
  std::vector<std::pair<int, std::string>> scenes;
  const std::regex name("learn([0-9]+)\\.pcd");
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (!e.is_regular_file() || !std::regex_match(f, m, name)) continue;
    const int n = std::stoi(m[1]);
    if ((n >= 0 && n <= 24) || (n >= 33 && n <= 44)) scenes.emplace_back(n, e.path().string());
  }
  std::sort(scenes.begin(), scenes.end());
  RecognitionSet s;
  s.title = "mOSD shapes";
  for (size_t k = 0; k < scenes.size(); ++k) {
    const auto& [n, path] = scenes[k];
    const std::string shape = n <= 24 ? "box" : "cylinder";
    const io::PointCloud c = io::ReadPcd(path);
    HSM_CHECK(c.organised() && c.label.size() == c.size(), DataError, path,
              ": an mOSD scene must be an organised cloud with a label field");
    const std::vector<int> obj = MosdObjects(c.label);
    const int objects = obj.empty() ? 0 : *std::max_element(obj.begin(), obj.end()) + 1;
    const std::string scene = std::filesystem::path(path).stem().string();
    std::vector<std::vector<int>> members(static_cast<size_t>(objects));
    for (size_t i = 0; i < obj.size(); ++i) {
      if (obj[i] >= 0) members[static_cast<size_t>(obj[i])].push_back(static_cast<int>(i));
    }
    for (int o = 0; o < objects; ++o) {
      RecognitionView v;
      v.name = scene + "/object-" + std::to_string(o + 1);
      v.category = shape;
      v.group = scene;
      bool valid = false;
      for (int i : members[o]) valid = valid || c.Valid(static_cast<size_t>(i));
      if (!valid) continue;
      v.cloud = perception::ObjectCrop(c, members[o], margin_px, v.name);
      s.views.push_back(std::move(v));
    }
    if (progress) progress(static_cast<int>(k) + 1, static_cast<int>(scenes.size()));
  }
  FinishSet(&s);
  HSM_CHECK(s.categories.size() == 2, DataError, dir,
            ": no mOSD learn scenes of both shapes (learn0-24 boxes, learn33-44 cylindric)");
  return s;
}

void MeshSetOptions::Check() const {
  HSM_CHECK(!elevations_deg.empty(), ConfigError, "meshes: give at least one elevation");
  for (double e : elevations_deg) {
    HSM_CHECK(e > 0 && e < 90, ConfigError, "meshes: elevations must be in (0, 90) degrees");
  }
  HSM_CHECK(azimuths >= 1, ConfigError, "meshes: azimuths must be >= 1");
  HSM_CHECK(distance_m > 0.5, ConfigError, "meshes: distance_m must be > 0.5 (the sensor's range)");
  HSM_CHECK(scale_jitter >= 0 && scale_jitter < 1, ConfigError,
            "meshes: scale_jitter must be in [0, 1)");
  HSM_CHECK(max_extent_m > 0, ConfigError, "meshes: max_extent_m must be > 0");
  HSM_CHECK(margin_px >= 0, ConfigError, "meshes: margin_px must be >= 0");
}

std::vector<MeshModel> FindMeshes(const std::string& root) {
  HSM_CHECK(std::filesystem::is_directory(root), DataError, root, ": not a folder");
  std::vector<MeshModel> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(
           root, std::filesystem::directory_options::follow_directory_symlink)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".obj" && ext != ".dae")) continue;
    std::filesystem::path dir = e.path().parent_path();
    if (dir.filename() == "meshes") dir = dir.parent_path();
    out.push_back({dir.filename().string(), e.path().string()});
  }
  HSM_CHECK(!out.empty(), DataError, root, ": no .obj or .dae mesh below this folder");
  std::sort(out.begin(), out.end(),
            [](const MeshModel& a, const MeshModel& b) { return a.path < b.path; });
  return out;
}

RecognitionSet RenderMeshSet(const std::vector<MeshModel>& meshes, const MeshSetOptions& o,
                             std::vector<std::string>* warnings,
                             const std::function<void(int, int)>& progress) {
  o.Check();
  RecognitionSet s;
  s.title = "rendered meshes";
  const io::CameraConfig cam;
  const sim::DepthSensor sensor;
  const int per_mesh = static_cast<int>(o.elevations_deg.size()) * o.azimuths;
  const int total = static_cast<int>(meshes.size()) * per_mesh;
  int done = 0, skipped = 0;
  for (size_t k = 0; k < meshes.size(); ++k) {
    const io::Mesh mesh = io::ReadMesh(meshes[k].path);
    for (const auto& w : mesh.warnings) warnings->push_back(w);
    const float extent = (mesh.Max() - mesh.Min()).maxCoeff();
    // No household object or piece of furniture is under 1 cm or over 5 m: such a mesh is in
    // another unit than its file says (an OBJ has none and is read as metres).
    HSM_CHECK(extent >= 0.01 && extent <= 5, DataError, meshes[k].path,
              ": the mesh's largest extent is ", extent,
              " m, not an object's: its vertices are not in metres (an OBJ file has no unit; "
              "convert it, or use COLLADA with its <unit meter>)");
    if (extent > o.max_extent_m) {
      warnings->push_back(internal::Concat(meshes[k].path, ": left out: its largest extent is ",
                                           extent, " m (views are of objects up to ",
                                           o.max_extent_m, " m)"));
      done += per_mesh;
      continue;
    }
    for (size_t e = 0; e < o.elevations_deg.size(); ++e) {
      for (int a = 0; a < o.azimuths; ++a) {
        const uint64_t view_seed = sim::Mix(sim::Mix(o.seed, k), e * 1000 + a);
        Rng rng(view_seed);
        const double scale = 1 + o.scale_jitter * (2 * rng.Uniform01() - 1);
        const double yaw = 2 * M_PI * rng.Uniform01();
        sim::OfficeScene scene;
        scene.meshes.push_back(
            sim::PlaceMesh(mesh, Eigen::Vector3d::Zero(), yaw, scale, meshes[k].category));
        Eigen::Vector3f lo = scene.meshes[0].vertices.front(), hi = lo;
        for (const auto& v : scene.meshes[0].vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
        const Eigen::Vector3d centre = (0.5f * (lo + hi)).cast<double>();
        const double el = o.elevations_deg[e] * M_PI / 180, az = 2 * M_PI * a / o.azimuths;
        const Eigen::Vector3d eye =
            centre + o.distance_m * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                                    std::cos(el) * std::sin(az), std::sin(el));
        const sim::RenderedFrame f =
            sim::RenderFrame(cam, sim::LookAt(eye, centre), {}, {}, scene, sensor, view_seed, 0);
        io::RgbdImages images;
        images.rgb = f.bgr;
        images.depth_m = f.depth_m;
        const io::PointCloud frame = io::RgbdToCloud(images, cam);
        std::vector<int> points;
        for (size_t i = 0; i < frame.size(); ++i) {
          if (frame.Valid(i) && f.objects_mask.data[i] == 1) points.push_back(static_cast<int>(i));
        }
        ++done;
        if (progress) progress(done, total);
        const std::string name = internal::Concat(meshes[k].category, "/elevation-",
                                                  o.elevations_deg[e], "/azimuth-", a);
        if (points.size() < 50) {
          ++skipped;
          continue;
        }
        RecognitionView view;
        view.name = name;
        view.category = meshes[k].category;
        view.group = internal::Concat(meshes[k].category, "/elevation-", o.elevations_deg[e]);
        view.cloud = perception::ObjectCrop(frame, points, o.margin_px, name);
        s.views.push_back(std::move(view));
      }
    }
  }
  if (skipped > 0) {
    warnings->push_back(internal::Concat(skipped,
                                         " rendered views had fewer than 50 object "
                                         "pixels with depth and were skipped"));
  }
  FinishSet(&s);
  HSM_CHECK(s.categories.size() >= 2, DataError,
            "rendered meshes: fewer than two categories with views");
  return s;
}

std::vector<FeatureSet> Table41FeatureSets(bool with_intensity) {
  std::vector<FeatureSet> all = {
      {"Intensity HSSL", {"intensity"}},
      {"HSSD", {"hssd"}},
      {"Depth HSSL", {"depth"}},
      {"HSSD + Depth HSSL", {"hssd", "depth"}},
      {"VFH", {"vfh"}},
      {"Intensity + Depth HSSL", {"intensity", "depth"}},
      {"HSSD + Intensity + Depth HSSL", {"hssd", "intensity", "depth"}},
  };
  if (with_intensity) return all;
  std::vector<FeatureSet> out;
  for (auto& f : all) {
    if (std::find(f.blocks.begin(), f.blocks.end(), "intensity") == f.blocks.end()) {
      out.push_back(std::move(f));
    }
  }
  return out;
}

void RecognitionOptions::Check() const {
  descriptor.Check();
  vfh.Check();
  svm.Check();
  if (trials < 1) throw ConfigError("trials must be >= 1");
  if (hold_out < 1) throw ConfigError("hold_out must be >= 1");
  if (threads < 1) throw ConfigError("threads must be >= 1");
}

Json FeatureResult::ToJson(const std::vector<std::string>& categories) const {
  const auto ms = learn::MeanStd(accuracy);
  return {{"feature", features.name},
          {"blocks", features.blocks},
          {"accuracy", accuracy},
          {"weights", weights},
          {"mean", ms.mean},
          {"std", ms.std},
          {"pooled", pooled.ToJson(categories)}};
}

RecognitionReport RunRecognitionProtocol(const RecognitionSet& set, const RecognitionOptions& o,
                                         const std::function<void(int, int)>& progress) {
  o.Check();
  const int n = static_cast<int>(set.views.size());
  const int k = static_cast<int>(set.categories.size());
  HSM_CHECK(k >= 2, DataError, set.title, ": recognition needs two categories or more");
  const std::vector<int> y = set.Labels();
  // The groups of every category.
  std::vector<std::vector<std::string>> groups(static_cast<size_t>(k));
  for (int i = 0; i < n; ++i) {
    auto& g = groups[static_cast<size_t>(y[i])];
    if (std::find(g.begin(), g.end(), set.views[i].group) == g.end()) {
      g.push_back(set.views[i].group);
    }
  }
  RecognitionReport r;
  r.title = set.title;
  r.categories = set.categories;
  r.views = n;
  for (int c = 0; c < k; ++c) {
    auto& g = groups[static_cast<size_t>(c)];
    std::sort(g.begin(), g.end());
    r.groups += static_cast<int>(g.size());
    HSM_CHECK(static_cast<int>(g.size()) > o.hold_out, DataError, set.title, ": category '",
              set.categories[c], "' has ", g.size(), " groups; holding out ", o.hold_out,
              " per trial needs at least ", o.hold_out + 1);
  }
  bool colour = true;
  for (const auto& v : set.views) colour = colour && v.cloud.rgb.size() == v.cloud.size();
  const std::vector<FeatureSet> rows = Table41FeatureSets(colour);
  std::vector<learn::ObjectChannel> channels = {learn::ObjectChannel::kSpin,
                                                learn::ObjectChannel::kDepth};
  if (colour) channels.insert(channels.begin() + 1, learn::ObjectChannel::kIntensity);
  for (const auto& f : rows) r.rows.push_back({f, {}, learn::ConfusionMatrix(k), {}});
  // Every row's blocks as indices into `channels` (-1: VFH).
  std::vector<std::vector<int>> row_channel;
  for (const auto& f : rows) {
    row_channel.emplace_back();
    for (const auto& b : f.blocks) {
      row_channel.back().push_back(
          b == "vfh" ? -1
                     : static_cast<int>(std::find(channels.begin(), channels.end(),
                                                  learn::ParseObjectChannel(b)) -
                                        channels.begin()));
    }
  }

  const int total = o.trials * (n + 1) + n;
  int done = 0;
  auto tick = [&](int add) {
    done += add;
    if (progress) progress(done, total);
  };
  // VFH needs no learning: once for every view.
  std::vector<std::vector<float>> vfh(static_cast<size_t>(n));
  std::vector<double> vfh_ms(static_cast<size_t>(n));
  learn::ParallelFor(n, o.threads, [&](int i) {
    const auto t0 = std::chrono::steady_clock::now();
    vfh[i] = perception::ComputeVfh(set.views[i].cloud, o.vfh, set.views[i].name);
    vfh_ms[i] = MsSince(t0);
    learn::ScaleToUnitLength(&vfh[i]);
  });
  r.vfh_ms = Median(vfh_ms);
  tick(n);

  Rng rng(o.seed);
  std::vector<double> dict_s, svm_ms;
  std::vector<std::vector<double>> block_ms(channels.size());
  for (int t = 0; t < o.trials; ++t) {
    std::vector<std::string> held;
    for (int c = 0; c < k; ++c) {
      std::vector<std::string> g = groups[static_cast<size_t>(c)];
      std::vector<int> order(g.size());
      for (size_t i = 0; i < g.size(); ++i) order[i] = static_cast<int>(i);
      learn::Shuffle(order, rng);
      for (int h = 0; h < o.hold_out; ++h) held.push_back(g[static_cast<size_t>(order[h])]);
    }
    r.held_out.push_back(held);
    std::vector<int> train, test;
    for (int i = 0; i < n; ++i) {
      const bool out = std::find(held.begin(), held.end(), set.views[i].group) != held.end();
      (out ? test : train).push_back(i);
    }
    // Dictionaries from this trial's training views only.
    std::vector<const io::PointCloud*> clouds;
    std::vector<std::string> names;
    for (int i : train) {
      clouds.push_back(&set.views[i].cloud);
      names.push_back(set.views[i].name);
    }
    learn::ObjectDescriptorOptions dopt = o.descriptor;
    dopt.coding.seed = o.descriptor.coding.seed + static_cast<uint64_t>(t) * 101;
    const auto t0 = std::chrono::steady_clock::now();
    const learn::ObjectDescriptor desc =
        learn::ObjectDescriptor::Learn(clouds, names, channels, dopt);
    dict_s.push_back(MsSince(t0) / 1000);
    tick(1);
    // Every view's blocks.
    std::vector<std::vector<std::vector<float>>> blocks(
        channels.size(), std::vector<std::vector<float>>(static_cast<size_t>(n)));
    std::vector<std::vector<double>> ms(channels.size(), std::vector<double>(n));
    learn::ParallelFor(n, o.threads, [&](int i) {
      for (size_t c = 0; c < channels.size(); ++c) {
        const auto t1 = std::chrono::steady_clock::now();
        blocks[c][i] = desc.Block(set.views[i].cloud, channels[c], set.views[i].name);
        ms[c][i] = MsSince(t1);
      }
    });
    for (size_t c = 0; c < channels.size(); ++c) {
      block_ms[c].insert(block_ms[c].end(), ms[c].begin(), ms[c].end());
    }
    tick(n);
    // Row f's blocks of view i.
    auto row_blocks = [&](size_t f, int i) {
      std::vector<std::vector<float>> v;
      for (const int c : row_channel[f]) {
        v.push_back(c < 0 ? vfh[i] : blocks[static_cast<size_t>(c)][i]);
      }
      return v;
    };
    std::vector<int> identity(static_cast<size_t>(k));
    for (int c = 0; c < k; ++c) identity[c] = c;
    for (size_t f = 0; f < rows.size(); ++f) {
      std::vector<std::vector<std::vector<float>>> xb;
      std::vector<int> yt;
      std::vector<std::string> gt;
      for (int i : train) {
        xb.push_back(row_blocks(f, i));
        yt.push_back(y[i]);
        gt.push_back(set.views[i].group);
      }
      std::vector<double> w(row_channel[f].size(), 1.0);
      if (o.weighting == learn::BlockWeighting::kInnerCv) {
        w = learn::ChooseBlockWeights(xb, yt, gt, k, o.svm, 3, o.threads);
      }
      r.rows[f].weights.push_back(w);
      std::vector<std::vector<float>> x;
      for (const auto& v : xb) x.push_back(learn::WeightedConcat(v, w));
      const auto svm = learn::LinearSvm::Train(x, yt, identity, k, o.svm, false);
      int correct = 0;
      const auto t1 = std::chrono::steady_clock::now();
      for (int i : test) {
        const int p = svm.Predict(learn::WeightedConcat(row_blocks(f, i), w));
        correct += p == y[i];
        r.rows[f].pooled.Add(y[i], p);
      }
      if (f + 1 == rows.size() && !test.empty()) svm_ms.push_back(MsSince(t1) / test.size());
      r.rows[f].accuracy.push_back(test.empty() ? 0 : static_cast<double>(correct) / test.size());
    }
  }
  r.dictionary_s = Median(dict_s);
  r.svm_ms = Median(svm_ms);
  for (size_t c = 0; c < channels.size(); ++c) {
    r.block_ms.emplace_back(std::string(learn::ObjectChannelName(channels[c])),
                            Median(block_ms[c]));
  }
  return r;
}

Json RecognitionReport::ToJson() const {
  Json j = JsonHeader("object-recognition-report", 1);
  j["title"] = title;
  j["categories"] = categories;
  j["views"] = views;
  j["groups"] = groups;
  j["held_out"] = held_out;
  j["rows"] = Json::array();
  for (const auto& row : rows) j["rows"].push_back(row.ToJson(categories));
  Json blocks = Json::object();
  for (const auto& [name, ms] : block_ms) blocks[name] = ms;
  j["timing"] = {{"dictionary_learning_s", dictionary_s},
                 {"vfh_ms", vfh_ms},
                 {"block_ms", blocks},
                 {"svm_predict_ms", svm_ms}};
  return j;
}

std::string RecognitionReport::Markdown() const {
  // Table 4-1 of the thesis (RGB-D Object Dataset, 10 categories), for reference.
  const std::map<std::string, std::string> thesis = {
      {"Intensity HSSL", "90.7 ± 4.8"},
      {"HSSD", "84.8 ± 4.8"},
      {"Depth HSSL", "85.7 ± 4.0"},
      {"HSSD + Depth HSSL", "91.3 ± 5.4"},
      {"VFH", "71.5 ± 2.6"},
      {"Intensity + Depth HSSL", "95.5 ± 3.4"},
      {"HSSD + Intensity + Depth HSSL", "96.9 ± 2.9"}};
  std::vector<std::vector<std::string>> table;
  for (const auto& row : rows) {
    const auto ms = learn::MeanStd(row.accuracy);
    table.push_back({row.features.name, Fixed(100 * ms.mean, 1) + " ± " + Fixed(100 * ms.std, 1),
                     Fixed(100 * row.pooled.accuracy(), 1), thesis.at(row.features.name)});
  }
  std::string s = "# Object recognition: " + title + "\n\n";
  s += std::to_string(views) + " views of " + std::to_string(groups) + " groups in " +
       std::to_string(categories.size()) + " categories (";
  for (size_t c = 0; c < categories.size(); ++c) {
    if (c) s += ", ";
    s += categories[c];
  }
  s += internal::Concat("); ", held_out.size(), " trials, each holding out ",
                        held_out.empty() ? 0 : held_out[0].size() / categories.size(),
                        " group(s) of every category.");
  s += " Accuracy over a trial's held-out views, mean ± sample "
       "std over trials; pooled: over every trial's held-out views.\n\n";
  s += MarkdownTable({"Feature", "Accuracy (%)", "pooled (%)", "thesis Table 4-1 (%)"}, table);
  s += "\nTiming (medians): dictionary learning " + Fixed(dictionary_s, 2) +
       " s per trial; per view: VFH " + Fixed(vfh_ms, 2) + " ms";
  for (const auto& [name, ms] : block_ms) s += ", " + name + " " + Fixed(ms, 2) + " ms";
  s += ", SVM prediction " + Fixed(svm_ms, 3) + " ms.\n";
  return s;
}

}  // namespace hsm::eval
