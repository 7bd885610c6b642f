#pragma once
// Triangle meshes (OBJ and COLLADA; other extensions are refused), through libhsm_mesh.so
// (plugin/mesh_assimp.cc; loaded on first use, so no other program pays for assimp).
//
// Vertices in metres: COLLADA's <unit meter> is applied (1, 0.001, 0.0254 in the Gazebo models);
// OBJ has no unit and is taken as metres (the YCB meshes are). COLLADA's up_axis is ignored by
// default: some files say Y_UP about vertex data whose up is z. Every node's transform is
// applied. Colour per vertex: the diffuse texture sampled at the vertex's texture coordinate
// when the texture is a PNG that exists (looked for relative to the mesh, then in
// ../materials/textures/ as Gazebo models keep them), else the material's diffuse colour. A
// missing or undecodable texture is not an error: it is named in `warnings`.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace hsm::io {

struct Mesh {
  std::string path;
  std::vector<Eigen::Vector3f> vertices;      // metres, the file's frame
  std::vector<Eigen::Vector3f> colours;       // per vertex, RGB reflectances in [0, 1]
  std::vector<std::array<int, 3>> triangles;  // vertex indices
  std::vector<std::string> warnings;          // textures not found or not decoded
  Eigen::Vector3f Min() const;                // bounding box (zero for an empty mesh)
  Eigen::Vector3f Max() const;
};

struct MeshReadOptions {
  bool ignore_up_axis = true;
};

// assimp reads the file in a child process that hsm watches: past the memory that
// limits.max_memory_mb leaves or limits.max_mesh_seconds (default 60 s + 10 s per MB) it is
// stopped, and a crash inside assimp is an error, so no mesh file can take the command down.
//
// DataError naming the file when it is not .obj or .dae, when a COLLADA file holds what assimp
// 5.2 is known to run out of memory on (an index list that is not numbers, a count beyond the
// file's size; named with its line), when assimp cannot read it, runs out of its limits or
// crashes, or when the mesh has no triangle; IoError when the file does not exist or
// libhsm_mesh.so cannot be loaded.
Mesh ReadMesh(const std::string& path, const MeshReadOptions& o = {});

}  // namespace hsm::io
