// fdphong/mesh.hpp: triangle meshes in CPU arrays (MeshData) and on the GPU (Mesh).
#pragma once

#include <fdphong/context.hpp>
#include <fdphong/image.hpp>
#include <fdphong/math.hpp>
#include <fdphong/result.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace fdphong {

/// An indexed triangle list. `normals`, `texCoords` and `seams` are either empty or one per position.
struct MeshData {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Vec2> texCoords;
  std::vector<std::uint32_t> indices;  ///< three per triangle
  /// Nonzero on the vertices of an edge this mesh shares with another mesh (io::markSharedEdges
  /// marks them across a scene's objects). Two meshes are two draws, often with two materials, so
  /// their patches can ask a shared edge for different levels; the cluster tier keeps an edge
  /// between two marked vertices at level 1 in every mode, as a plain cluster's, and the meshes meet
  /// without a crack. (Not kept with Config::clusters off or in capture(), which have no clusters.)
  /// Creases (edges whose two sides have their own vertices with other normals) need no marks:
  /// Mesh::create finds them and keeps them watertight in every subdivision mode.
  std::vector<std::uint8_t> seams;

  std::size_t triangleCount() const { return indices.size() / 3; }
  /// Checks sizes, index range and finiteness; the error names the first problem found.
  Status validate() const;
};

/// Attribute locations the shaders read (used for fdphong's own meshes and expected in a host VAO).
struct AttributeLocations {
  std::uint32_t position = 0;  ///< vec3
  std::uint32_t normal = 1;  ///< vec3
  std::uint32_t texCoord = 2;  ///< vec2 (optional in a host VAO: a disabled array reads (0, 0))
  std::uint32_t plain = 3;  ///< float, fdphong's own meshes only: the cluster tier's per-vertex flag
  /// vec4 each, fdphong's own meshes with creases only: the vertex's two crease entries (the other
  /// end's position key, the kind, the other side's normal; src/shading/creases.hpp). At the top of
  /// the 16 locations every GL 4 context has, out of the way of a host's own.
  std::uint32_t creaseA = 14;
  std::uint32_t creaseB = 15;
  /// float, fdphong's own meshes with creases only: the key of the vertex's position.
  std::uint32_t creaseKey = 13;
};

/// A mesh fdphong uploaded: a VAO with positions, normals, texture coordinates and 32-bit indices.
class Mesh {
 public:
  /// Uploads `data` (validated first). Missing normals are an error (the loaders compute them).
  static Result<Mesh> create(const Context& context, const MeshData& data, AttributeLocations locations = {});

  Mesh(Mesh&&) noexcept;
  Mesh& operator=(Mesh&&) noexcept;
  ~Mesh();

  std::uint32_t vertexArray() const;  ///< GL name of the VAO
  std::uint32_t indexCount() const;
  std::uint32_t triangleCount() const { return indexCount() / 3; }

  struct Impl;

 private:
  friend class Renderer;  // the cluster tier reads the mesh's clusters
  explicit Mesh(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// A 2D RGBA8 texture with mipmaps (for the base colour).
class Texture {
 public:
  static Result<Texture> create(const Context& context, const Image& image);
  Texture(Texture&&) noexcept;
  Texture& operator=(Texture&&) noexcept;
  ~Texture();
  std::uint32_t id() const;

  struct Impl;

 private:
  explicit Texture(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fdphong
