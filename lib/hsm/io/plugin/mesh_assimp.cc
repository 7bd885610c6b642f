// libhsm_mesh.so: meshes read by assimp (Debian's libassimp 5.2), behind the C interface that
// io/mesh.cc loads. A shared library of its own so that only the programs that read meshes load
// assimp and its codecs.
//
// The importer triangulates, joins identical vertices and applies every node's transform
// (pre-transformed vertices: an instanced part lands where the scene puts it); COLLADA's
// <unit meter> scales the vertices to metres (assimp applies it to the root node), while its
// up_axis is ignored when asked (some files say Y_UP about z-up vertex data).
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <vector>

namespace {

void Message(char* err, size_t len, const std::string& what) {
  if (err && len > 0) std::snprintf(err, len, "%s", what.c_str());
}

struct Loaded {
  std::vector<float> xyz, uv, rgb;   // per vertex (uv NaN without texture coordinates)
  std::vector<int> material;         // per vertex
  std::vector<int> tri;              // 3 per triangle
  std::vector<std::string> texture;  // per material: the diffuse texture's path, "" none
};

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int hsm_mesh_version() { return 1; }

// Reads a mesh file; returns a handle for hsm_mesh_get, or null (message in err).
__attribute__((visibility("default"))) void* hsm_mesh_open(const char* path, int ignore_up_axis,
                                                           char* err, size_t err_len) {
  try {
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, ignore_up_axis != 0);
    const aiScene* scene =
        importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                    aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
      Message(err, err_len, importer.GetErrorString());
      return nullptr;
    }
    auto out = std::make_unique<Loaded>();
    for (unsigned m = 0; m < scene->mNumMaterials; ++m) {
      aiString tex;
      const aiMaterial* mat = scene->mMaterials[m];
      out->texture.push_back(mat->GetTexture(aiTextureType_DIFFUSE, 0, &tex) == AI_SUCCESS
                                 ? std::string(tex.C_Str())
                                 : std::string());
    }
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
      const aiMesh* mesh = scene->mMeshes[k];
      if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
      const int base = static_cast<int>(out->xyz.size() / 3);
      aiColor4D kd(0.6f, 0.6f, 0.6f, 1);
      if (mesh->mMaterialIndex < scene->mNumMaterials) {
        scene->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, kd);
      }
      for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
        const aiVector3D& v = mesh->mVertices[i];
        out->xyz.insert(out->xyz.end(), {v.x, v.y, v.z});
        if (mesh->HasTextureCoords(0)) {
          out->uv.insert(out->uv.end(),
                         {mesh->mTextureCoords[0][i].x, mesh->mTextureCoords[0][i].y});
        } else {
          out->uv.insert(out->uv.end(), {nan, nan});
        }
        if (mesh->HasVertexColors(0)) {
          const aiColor4D& c = mesh->mColors[0][i];
          out->rgb.insert(out->rgb.end(), {c.r, c.g, c.b});
        } else {
          out->rgb.insert(out->rgb.end(), {kd.r, kd.g, kd.b});
        }
        out->material.push_back(static_cast<int>(mesh->mMaterialIndex));
      }
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) continue;
        for (int j = 0; j < 3; ++j) out->tri.push_back(base + static_cast<int>(face.mIndices[j]));
      }
    }
    return out.release();
  } catch (const std::bad_alloc&) {
    Message(err, err_len, "out of memory");
    return nullptr;
  } catch (const std::exception& e) {
    Message(err, err_len, e.what());
    return nullptr;
  } catch (...) {
    Message(err, err_len, "unknown error in assimp");
    return nullptr;
  }
}

// Counts of an opened mesh: vertices, triangles, materials.
__attribute__((visibility("default"))) void hsm_mesh_counts(void* h, long* vertices,
                                                            long* triangles, long* materials) {
  const auto* m = static_cast<const Loaded*>(h);
  *vertices = static_cast<long>(m->xyz.size() / 3);
  *triangles = static_cast<long>(m->tri.size() / 3);
  *materials = static_cast<long>(m->texture.size());
}

// Copies an opened mesh into the caller's arrays (sized by hsm_mesh_counts): xyz and rgb 3 per
// vertex, uv 2 per vertex, material 1 per vertex, tri 3 per triangle.
__attribute__((visibility("default"))) void hsm_mesh_copy(void* h, float* xyz, float* uv,
                                                          float* rgb, int* material, int* tri) {
  const auto* m = static_cast<const Loaded*>(h);
  std::copy(m->xyz.begin(), m->xyz.end(), xyz);
  std::copy(m->uv.begin(), m->uv.end(), uv);
  std::copy(m->rgb.begin(), m->rgb.end(), rgb);
  std::copy(m->material.begin(), m->material.end(), material);
  std::copy(m->tri.begin(), m->tri.end(), tri);
}

// The diffuse texture path of material k as the file names it ("" none); returns its length, -1
// for no such material.
__attribute__((visibility("default"))) long hsm_mesh_texture(void* h, long k, char* out,
                                                             size_t len) {
  const auto* m = static_cast<const Loaded*>(h);
  if (k < 0 || static_cast<size_t>(k) >= m->texture.size()) return -1;
  const std::string& t = m->texture[static_cast<size_t>(k)];
  if (out && len > 0) std::snprintf(out, len, "%s", t.c_str());
  return static_cast<long>(t.size());
}

__attribute__((visibility("default"))) void hsm_mesh_close(void* h) {
  delete static_cast<Loaded*>(h);
}

}  // extern "C"
