#include "hsm/io/mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string_view>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/limits.h"
#include "hsm/core/plugin.h"
#include "hsm/core/watched_child.h"
#include "hsm/io/image.h"

namespace hsm::io {

namespace fs = std::filesystem;

Eigen::Vector3f Mesh::Min() const {
  if (vertices.empty()) return Eigen::Vector3f::Zero();
  Eigen::Vector3f m = vertices.front();
  for (const auto& v : vertices) m = m.cwiseMin(v);
  return m;
}

Eigen::Vector3f Mesh::Max() const {
  if (vertices.empty()) return Eigen::Vector3f::Zero();
  Eigen::Vector3f m = vertices.front();
  for (const auto& v : vertices) m = m.cwiseMax(v);
  return m;
}

namespace {

struct MeshPlugin {
  using Open = void* (*)(const char*, int, char*, size_t);
  using Counts = void (*)(void*, long*, long*, long*);
  using Copy = void (*)(void*, float*, float*, float*, int*, int*);
  using Texture = long (*)(void*, long, char*, size_t);
  using Close = void (*)(void*);
  Open open;
  Counts counts;
  Copy copy;
  Texture texture;
  Close close;
};

const MeshPlugin& Plugin() {
  static const MeshPlugin p = [] {
    const PluginLibrary lib = OpenPlugin("libhsm_mesh.so", "hsm_mesh_version", 1, "Meshes");
    return MeshPlugin{PluginFunction<MeshPlugin::Open>(lib, "hsm_mesh_open"),
                      PluginFunction<MeshPlugin::Counts>(lib, "hsm_mesh_counts"),
                      PluginFunction<MeshPlugin::Copy>(lib, "hsm_mesh_copy"),
                      PluginFunction<MeshPlugin::Texture>(lib, "hsm_mesh_texture"),
                      PluginFunction<MeshPlugin::Close>(lib, "hsm_mesh_close")};
  }();
  return p;
}

// The texture file a material names: relative to the mesh, then by its bare name in
// ../materials/textures/ (Gazebo's layout); "" when neither exists.
std::string FindTexture(const fs::path& mesh, const std::string& name) {
  if (name.empty()) return "";
  const fs::path dir = mesh.parent_path();
  const fs::path named(name);
  for (const fs::path& p :
       {dir / named, dir / ".." / "materials" / "textures" / named.filename()}) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.lexically_normal().string();
  }
  return "";
}

// What assimp 5.2's COLLADA reader cannot be given, checked on the file's text before it is:
//  - a <p> index list holding anything but integers and white space: the reader stops
//    advancing at the first other character (a '$', an entity, a comment) and appends zeros
//    until memory runs out;
//  - a count attribute beyond the file's size: arrays are reserved and zero-filled to the
//    count before their values are read, so a corrupted count asks for gigabytes. Each counted
//    item takes at least one character of the file, so no true count is larger.
// Both are refused, naming the line; a file that passes is no different for assimp. This scan
// of the text only gives the common corruptions a precise message: what it misses (a '>' in an
// attribute, a count in another spelling) is stopped by the watched child process below.
void CheckColladaText(const std::string& text, const std::string& path) {
  const auto line_of = [&](size_t at) {
    return 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  };
  const auto is_space = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f';
  };
  for (size_t at = text.find("count=\""); at != std::string::npos;
       at = text.find("count=\"", at + 1)) {
    if (at > 0 && (std::isalnum(static_cast<unsigned char>(text[at - 1])) || text[at - 1] == '_'))
      continue;  // another attribute whose name ends in "count"
    size_t v = at + 7, digits = 0;
    uint64_t n = 0;
    while (v < text.size() && std::isdigit(static_cast<unsigned char>(text[v])) && digits < 20)
      n = 10 * n + static_cast<uint64_t>(text[v++] - '0'), ++digits;
    HSM_CHECK(n <= text.size() && digits < 20, DataError, path, ":", line_of(at), ": count ",
              text.substr(at + 7, std::min<size_t>(digits, 20)), " is more than the file's ",
              text.size(), " bytes could hold");
  }
  for (size_t at = text.find("<p"); at != std::string::npos; at = text.find("<p", at + 1)) {
    const size_t after = at + 2;
    if (after >= text.size() || !(text[after] == '>' || is_space(text[after]))) continue;
    const size_t close = text.find('>', after);
    if (close == std::string::npos || text[close - 1] == '/') continue;  // <p/>: no list
    size_t k = close + 1;
    while (k < text.size() && (std::isdigit(static_cast<unsigned char>(text[k])) ||
                               text[k] == '-' || text[k] == '+' || is_space(text[k])))
      ++k;
    size_t end = k + 3;
    while (end < text.size() && is_space(text[end])) ++end;
    HSM_CHECK(text.compare(k, 3, "</p") == 0 && end < text.size() && text[end] == '>', DataError,
              path, ":", line_of(k), ": a <p> index list holds '",
              text.substr(k, std::min<size_t>(8, text.size() - k)),
              "', where only integers and white space can be read");
  }
}

// What the plugin gives for a mesh file: per vertex xyz, uv and rgb (3, 2, 3 floats) and its
// material; 3 vertex indices per triangle; per material its texture path ("" none).
struct Loaded {
  std::vector<float> xyz, uv, rgb;
  std::vector<int> material, tri;
  std::vector<std::string> textures;
};

// Serialised for the pipe: a status byte (0 read, 1 an error message follows), then the arrays
// each as a 64-bit count and its elements, then the textures as a count and (length, bytes).
template <typename T>
void PutArray(const std::vector<T>& v, std::string* out) {
  const uint64_t n = v.size();
  out->append(reinterpret_cast<const char*>(&n), sizeof n);
  if (!v.empty()) out->append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

template <typename T>
bool GetArray(std::string_view* in, std::vector<T>* v) {
  uint64_t n = 0;
  if (in->size() < sizeof n) return false;
  std::memcpy(&n, in->data(), sizeof n);
  in->remove_prefix(sizeof n);
  if (n > in->size() / sizeof(T)) return false;
  v->resize(n);
  if (n > 0) std::memcpy(v->data(), in->data(), n * sizeof(T));  // data() may be null when empty
  in->remove_prefix(n * sizeof(T));
  return true;
}

// In the child: the plugin's reading of the file, serialised.
std::string LoadForPipe(const MeshPlugin& p, const std::string& path, bool ignore_up_axis) {
  char err[512] = {};
  void* raw = p.open(path.c_str(), ignore_up_axis ? 1 : 0, err, sizeof err);
  // assimp's importer turns a bad_alloc into its error string; the plugin's own says so too.
  if (!raw && (std::string(err) == "out of memory" || std::string(err) == "std::bad_alloc"))
    throw std::bad_alloc();
  if (!raw) throw DataError(std::string("not a mesh assimp can read: ") + err);
  const std::unique_ptr<void, MeshPlugin::Close> h(raw, p.close);
  long nv = 0, nt = 0, nm = 0;
  p.counts(h.get(), &nv, &nt, &nm);
  Loaded l;
  l.xyz.resize(3 * static_cast<size_t>(nv));
  l.uv.resize(2 * static_cast<size_t>(nv));
  l.rgb.resize(3 * static_cast<size_t>(nv));
  l.material.resize(static_cast<size_t>(nv));
  l.tri.resize(3 * static_cast<size_t>(nt));
  p.copy(h.get(), l.xyz.data(), l.uv.data(), l.rgb.data(), l.material.data(), l.tri.data());
  std::string out;
  PutArray(l.xyz, &out);
  PutArray(l.uv, &out);
  PutArray(l.rgb, &out);
  PutArray(l.material, &out);
  PutArray(l.tri, &out);
  PutArray(std::vector<uint64_t>{static_cast<uint64_t>(nm)}, &out);
  for (long k = 0; k < nm; ++k) {
    const long len = p.texture(h.get(), k, nullptr, 0);
    std::vector<char> buf(static_cast<size_t>(std::max(0L, len)) + 1, '\0');
    p.texture(h.get(), k, buf.data(), buf.size());
    PutArray(std::vector<char>(buf.begin(), buf.end() - 1), &out);
  }
  return out;
}

// assimp reads the file in a child process that this one watches (core/watched_child.h), so
// that nothing assimp does with a malformed file harms the command: the child is killed when its
// memory passes what the memory limit leaves (limits.max_memory_mb less this process' own) or
// when it takes longer than limits.max_mesh_seconds, and a crash (assimp 5.2 overflows its stack
// on a node that instances itself, loops without end on a controller that is its own source) is
// an error naming the file. A clean read comes back through a pipe.
Loaded LoadIsolated(const std::string& path, bool ignore_up_axis) {
  const MeshPlugin& p = Plugin();  // loaded here, before the fork: the child loads nothing
  WatchedChildLimits limits;
  limits.memory_mb = std::max(256.0, MemoryLimitMb() - ResidentMemoryMb());
  std::error_code ec;
  const double file_mb = static_cast<double>(fs::file_size(path, ec)) / 1e6;
  limits.seconds = CurrentLimits().max_mesh_seconds > 0 ? CurrentLimits().max_mesh_seconds
                                                        : 60 + 10 * (ec ? 0 : file_mb);
  const WatchedChildResult r =
      RunInWatchedChild([&] { return LoadForPipe(p, path, ignore_up_axis); }, limits, path);
  const std::string memory_hint = LimitHint("max_memory_mb", std::round(MemoryLimitMb()));
  HSM_CHECK(!r.over_memory, DataError, path, ": assimp used more than ",
            std::lround(limits.memory_mb), " MB reading it, what the memory limit leaves",
            memory_hint);
  HSM_CHECK(!r.over_time, DataError, path, ": assimp took more than ", std::lround(limits.seconds),
            " s reading it", LimitHint("max_mesh_seconds", std::round(limits.seconds)));
  HSM_CHECK(!r.out_of_memory, DataError, path,
            ": assimp ran out of the memory left to it reading the file", memory_hint);
  HSM_CHECK(!r.threw, DataError, path, ": ", r.exception);
  HSM_CHECK(r.ok(), DataError, path, ": assimp crashed reading it (", r.Crash(), ")");
  const std::string& got = r.output;
  Loaded l;
  std::string_view in(got);
  std::vector<uint64_t> nm;
  bool ok = GetArray(&in, &l.xyz) && GetArray(&in, &l.uv) && GetArray(&in, &l.rgb) &&
            GetArray(&in, &l.material) && GetArray(&in, &l.tri) && GetArray(&in, &nm) &&
            nm.size() == 1 && nm[0] <= in.size();
  for (uint64_t k = 0; ok && k < nm[0]; ++k) {
    std::vector<char> t;
    ok = GetArray(&in, &t);
    l.textures.emplace_back(t.begin(), t.end());
  }
  const size_t nv = l.material.size();
  ok = ok && in.empty() && l.xyz.size() == 3 * nv && l.uv.size() == 2 * nv &&
       l.rgb.size() == 3 * nv && l.tri.size() % 3 == 0;
  HSM_CHECK(ok, DataError, path, ": the mesh reader's answer is malformed");
  return l;
}

}  // namespace

Mesh ReadMesh(const std::string& path, const MeshReadOptions& o) {
  HSM_CHECK(fs::is_regular_file(path), IoError, path, ": no such mesh file");
  // Only the formats hsm's mesh sets use, and fuzzed: assimp 5.2's PLY reader, for one, loops
  // without end on some malformed files.
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  HSM_CHECK(ext == ".obj" || ext == ".dae", DataError, path,
            ": hsm reads OBJ (.obj) and COLLADA (.dae) meshes, not '", ext,
            "' files; convert it to one of them (e.g. with assimp export)");
  if (ext == ".dae") CheckColladaText(ReadTextFile(path), path);
  const Loaded l = LoadIsolated(path, o.ignore_up_axis);
  const long nv = static_cast<long>(l.xyz.size() / 3), nt = static_cast<long>(l.tri.size() / 3);
  const std::vector<float>&xyz = l.xyz, &uv = l.uv, &rgb = l.rgb;
  const std::vector<int>&tri = l.tri, &material = l.material;
  const std::vector<std::string>& textures = l.textures;
  HSM_CHECK(nt > 0, DataError, path, ": the mesh has no triangle");

  Mesh m;
  m.path = path;
  m.vertices.resize(static_cast<size_t>(nv));
  m.colours.resize(static_cast<size_t>(nv));
  for (long i = 0; i < nv; ++i) {
    m.vertices[i] = Eigen::Vector3f(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    m.colours[i] =
        Eigen::Vector3f(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]).cwiseMax(0).cwiseMin(1);
    HSM_CHECK(m.vertices[i].allFinite(), DataError, path, ": vertex ", i, " is not finite");
  }
  for (long t = 0; t < nt; ++t) {
    const std::array<int, 3> f = {tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]};
    for (int v : f) HSM_CHECK(v >= 0 && v < nv, DataError, path, ": triangle ", t, " out of range");
    m.triangles.push_back(f);
  }
  // Textures: sampled at each vertex of the materials that have one.
  std::map<int, cv::Mat> images;
  for (size_t k = 0; k < textures.size(); ++k) {
    if (textures[k].empty()) continue;
    const std::string file = FindTexture(path, textures[k]);
    if (file.empty()) {
      m.warnings.push_back(path + ": texture '" + textures[k] +
                           "' not found; the material's colour is used");
      continue;
    }
    try {
      images[static_cast<int>(k)] = ReadPng(file);
    } catch (const Error& e) {
      m.warnings.push_back(file + ": texture not decoded (" + e.what() +
                           "); the material's colour is used");
    }
  }
  for (auto it = images.begin(); it != images.end();) {
    if (it->second.depth() == CV_8U) {
      ++it;
      continue;
    }
    m.warnings.push_back(internal::Concat(path, ": texture of material ", it->first,
                                          " is not 8-bit; the material's colour is used"));
    it = images.erase(it);
  }
  for (long i = 0; i < nv; ++i) {
    const auto it = images.find(material[i]);
    if (it == images.end() || !std::isfinite(uv[2 * i])) continue;
    const cv::Mat& img = it->second;
    const float u = uv[2 * i] - std::floor(uv[2 * i]),
                v = uv[2 * i + 1] - std::floor(uv[2 * i + 1]);
    const int c = std::clamp(static_cast<int>(u * img.cols), 0, img.cols - 1);
    const int r = std::clamp(static_cast<int>((1 - v) * img.rows), 0, img.rows - 1);
    const uint8_t* px = img.ptr<uint8_t>(r) + static_cast<size_t>(c) * img.channels();
    if (img.channels() >= 3) {
      m.colours[i] = Eigen::Vector3f(px[2], px[1], px[0]) / 255.0f;  // BGR
    } else {
      m.colours[i].setConstant(px[0] / 255.0f);
    }
  }
  return m;
}

}  // namespace hsm::io
