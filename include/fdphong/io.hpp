// fdphong/io.hpp: scenes from files and builtin generators, target fdphong::io (no GL).
//
// Every loader validates what it reads: a malformed, truncated or wrongly typed file, an index
// out of range, NaN or Inf data or a missing buffer is an Error naming the file and the problem.
#pragma once

#include <fdphong/image.hpp>
#include <fdphong/math.hpp>
#include <fdphong/mesh.hpp>
#include <fdphong/scene_types.hpp>
#include <fdphong/result.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fdphong::io {

struct SceneObject {
  std::string name;
  /// Always has normals. Where the file has none they are computed as its format defines them:
  /// OBJ faces per smoothing group (group 0, no `s`, flat), glTF primitives flat.
  MeshData mesh;
  Material material;  ///< baseColourTexture is 0 here; see textureIndex
  Mat4 transform;  ///< object -> world, in double: glTF node hierarchy flattened; OBJ objects
      ///< are re-centred on their bounds and the offset is this translation
  int textureIndex = -1;  ///< index into Scene::textures, -1 for none
};

struct Scene {
  std::vector<SceneObject> objects;
  std::vector<Image> textures;
  std::vector<std::string> warnings;  ///< things skipped (points, lines, unsupported optional data)
  Vec3 boundsMin{0, 0, 0};  ///< world-space bounds of every object
  Vec3 boundsMax{0, 0, 0};
  /// The bounds' centre in double: aim a camera at it (lookAt takes Vec3d) so a scene 1e6 units
  /// from the origin is framed as exactly as one at the origin; boundsMin/Max are rounded to float.
  Vec3d boundsCentre{0, 0, 0};

  std::size_t triangleCount() const;
  /// Recomputes boundsMin/boundsMax/boundsCentre from the objects' transformed positions (in double).
  void computeBounds();
};

/// "builtin:NAME", a .gltf/.glb file or an .obj file.
Result<Scene> loadScene(const std::string& source);
Result<Scene> loadGltf(const std::string& path);
Result<Scene> loadObj(const std::string& path);
/// glTF (JSON or GLB, told apart by the "glTF" magic) from memory, e.g. for fuzzers. External
/// files (buffers or images by URI) are refused; `name` stands for the file in error texts.
Result<Scene> loadGltfFromMemory(const void* bytes, std::size_t size, const std::string& name);
/// OBJ text from memory. `mtlText`, when not empty, is the material library every `mtllib`
/// line refers to; otherwise `mtllib` lines give a warning. `name` stands for the file in errors.
Result<Scene> loadObjFromMemory(const void* bytes, std::size_t size, const std::string& name,
                                const std::string& mtlText = {});
/// Builtin scenes: see builtinSceneNames().
Result<Scene> builtinScene(const std::string& name);
std::vector<std::string> builtinSceneNames();
/// The scene fdphong-render and the viewer show when none is given.
std::string defaultSceneName();

/// Angle-weighted vertex normals from the triangles (Thuermer & Wuethrich); zero-area triangles
/// contribute nothing and a vertex with no usable triangle gets (0, 0, 1).
void computeNormals(MeshData& mesh);
/// Marks in MeshData::seams the vertices of every edge that two objects of `scene` share: the same
/// two positions, bit for bit, under the same transform. (Objects drawn apart meet without a crack
/// only where both draw the edge alike.) The OBJ and glTF loaders call it; objects without such an
/// edge keep `seams` empty.
void markSharedEdges(Scene& scene);

// Writers (used by fdphong-assetgen and the tests): one mesh, one material.
struct GltfWriteOptions {
  bool binary = false;  ///< true: GLB; false: .gltf JSON with the buffer as a data URI
  std::string name = "mesh";
  Vec3 baseColour{0.8f, 0.8f, 0.8f};
  float metallic = 0.0f;
  float roughness = 0.5f;
};
/// glTF 2.0 bytes for `mesh` (positions, normals and texture coordinates when present, u32 indices).
std::vector<unsigned char> encodeGltf(const MeshData& mesh, const GltfWriteOptions& options = {});
/// OBJ text for `mesh`; with a non-empty `mtlFile` it says `mtllib mtlFile` and `usemtl materialName`.
std::string encodeObj(const MeshData& mesh, const std::string& mtlFile = {},
                      const std::string& materialName = "material");
/// MTL text with one material (Ka, Kd, Ks, Ns).
std::string encodeMtl(const std::string& materialName, const Material& material);
/// A `data:` URI holding `bytes` in base64 (RFC 4648), the way a .gltf embeds a buffer or an image.
std::string dataUri(const std::vector<unsigned char>& bytes, const std::string& mediaType = "application/octet-stream");

// Generators (object space, unit size), used by the builtin scenes and the tests.
MeshData makeUvSphere(int segments, int rings, float radius = 1.0f);
MeshData makeIcosphere(int subdivisions, float radius = 1.0f);
MeshData makeTorus(int majorSegments, int minorSegments, float majorRadius = 1.0f, float minorRadius = 0.35f);
MeshData makePlane(int cells, float size = 2.0f);

// Seeded generators of meshes nobody tuned fdphong for (corpus.cpp): welded, normals from the
// triangles. A blob is a closed lumpy sphere of 2 x segments x (rings - 1) jittered triangles; a
// sliver lathe a closed vase of few rings and many segments (triangles ~50-100 times longer than
// wide); a terrain a jittered heightfield of 2 x cells^2 triangles.
MeshData makeBlob(int segments, int rings, std::uint32_t seed);
MeshData makeJitteredTorus(int majorSegments, int minorSegments, std::uint32_t seed);
MeshData makeSliverLathe(int segments, int rings, std::uint32_t seed);
MeshData makeTerrain(int cells, std::uint32_t seed);
/// The corpus generators, each a builtin scene "builtin:NAME" or "builtin:NAME:SEED" (seed 1 by
/// default): blob (224 triangles), dense-blob (36 096), jittered-torus (400), slivers (2 304),
/// terrain (1 152).
std::vector<std::string> corpusGeneratorNames();
Result<MeshData> corpusMesh(const std::string& name, std::uint32_t seed);

}  // namespace fdphong::io
