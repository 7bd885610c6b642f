#include "hsm/io/mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/plugin.h"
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
// Both are refused, naming the line; a file that passes is no different for assimp.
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
  const MeshPlugin& p = Plugin();
  char err[512] = {};
  void* raw = p.open(path.c_str(), o.ignore_up_axis ? 1 : 0, err, sizeof err);
  HSM_CHECK(raw, DataError, path, ": not a mesh assimp can read: ", err);
  // Closed however this function leaves (an allocation below may throw).
  const std::unique_ptr<void, MeshPlugin::Close> h(raw, p.close);
  long nv = 0, nt = 0, nm = 0;
  p.counts(h.get(), &nv, &nt, &nm);
  std::vector<float> xyz(3 * static_cast<size_t>(nv)), uv(2 * static_cast<size_t>(nv)),
      rgb(3 * static_cast<size_t>(nv));
  std::vector<int> material(static_cast<size_t>(nv)), tri(3 * static_cast<size_t>(nt));
  p.copy(h.get(), xyz.data(), uv.data(), rgb.data(), material.data(), tri.data());
  std::vector<std::string> textures;
  for (long k = 0; k < nm; ++k) {
    const long len = p.texture(h.get(), k, nullptr, 0);
    std::vector<char> buf(static_cast<size_t>(std::max(0L, len)) + 1, '\0');
    p.texture(h.get(), k, buf.data(), buf.size());
    textures.emplace_back(buf.data());
  }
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
