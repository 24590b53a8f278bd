#include <fdphong/mesh.hpp>

#include "gl/context_impl.hpp"
#include "gl/handle.hpp"
#include "gl/state_guard.hpp"
#include "shading/creases.hpp"
#include "shading/mesh_impl.hpp"

#include <string>

namespace fdphong {

Mesh::Mesh(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Mesh::Mesh(Mesh&&) noexcept = default;
Mesh& Mesh::operator=(Mesh&&) noexcept = default;
Mesh::~Mesh() = default;
std::uint32_t Mesh::vertexArray() const { return impl_->vao.id(); }
std::uint32_t Mesh::indexCount() const { return impl_->indexCount; }

Result<Mesh> Mesh::create(const Context& context, const MeshData& data, AttributeLocations locations) {
  if (Status valid = data.validate(); !valid) return Error{valid.error()};
  if (data.normals.empty()) return Error{"mesh has no normals (fdphong::io computes them when a file lacks them)"};
  const gl::Functions& gl = context.impl().gl;
  auto impl = std::make_unique<Impl>();
  // Creases: the partners' normals, and copies of the vertices that need them (creases.hpp).
  shading::CreaseSplit split;
  impl->creased = shading::splitAtCreases(data, split);
  const MeshData& mesh = impl->creased ? split.mesh : data;
  impl->indexCount = std::uint32_t(mesh.indices.size());
  // Clusters of the cluster tier; the index buffer holds each cluster's triangles contiguously.
  std::vector<std::uint32_t> indices;
  impl->clusters = shading::buildClusters(data, indices, impl->creased ? &split : nullptr);
  if (indices.size() != mesh.indices.size()) {  // never seen: meshoptimizer keeps every triangle
    indices = mesh.indices;
    impl->clusters = shading::ClusterSet{};
  }
  if (!impl->clusters.clusters.empty()) {
    impl->geometry = {mesh.positions, mesh.normals, indices, {}, {}};
    if (impl->creased) {
      impl->geometry.creaseKey = split.key;
      impl->geometry.creaseEntries = split.entries;
    }
  }
  if (!mesh.seams.empty()) {
    impl->seams.resize(mesh.seams.size());
    for (std::size_t i = 0; i < mesh.seams.size(); ++i) impl->seams[i] = mesh.seams[i] ? shading::kPlainVertex : 0;
  }
  impl->plainUploaded = impl->seams;
  impl->plainUploaded.resize(mesh.positions.size(), 0);
  // Interleaved: position, normal, texcoord (8 floats).
  std::vector<float> interleaved;
  interleaved.reserve(mesh.positions.size() * 8);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3& p = mesh.positions[i];
    const Vec3& n = mesh.normals[i];
    Vec2 t = mesh.texCoords.empty() ? Vec2{} : mesh.texCoords[i];
    interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y});
  }
  // The creases' attributes (subdivision.vert): two entries, each the partner normal and the other
  // end's key + 1 (negative for three or more sides, 0 for none), and the position's key (9 floats,
  // exact: the keys are under 2^24).
  std::vector<float> creases;
  if (impl->creased) {
    creases.reserve(mesh.positions.size() * 9);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      for (const shading::CreaseEntry& e : split.entries[i]) {
        const float toward = e.kind == shading::CreaseKind::None ? 0.0f : float(e.toward + 1);
        creases.insert(creases.end(), {e.partner.x, e.partner.y, e.partner.z,
                                       e.kind == shading::CreaseKind::Whole ? -toward : toward});
      }
      creases.push_back(float(split.key[i]));
    }
  }
  gl::ErrorScope errors(context.impl(), "mesh upload");
  {
    auto keptVao = gl::keepVertexArray(gl);
    auto keptArray = gl::keepBuffer(gl, GL_ARRAY_BUFFER);
    impl->vao = gl::VertexArray::create(gl);
    impl->vertices = gl::Buffer::create(gl);
    impl->elements = gl::Buffer::create(gl);
    gl.BindVertexArray(impl->vao.id());
    gl.BindBuffer(GL_ARRAY_BUFFER, impl->vertices.id());
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(interleaved.size() * sizeof(float)), interleaved.data(), GL_STATIC_DRAW);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, impl->elements.id());
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(),
                  GL_STATIC_DRAW);
    const GLsizei stride = 8 * sizeof(float);
    gl.EnableVertexAttribArray(locations.position);
    gl.VertexAttribPointer(locations.position, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.EnableVertexAttribArray(locations.normal);
    gl.VertexAttribPointer(locations.normal, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
    gl.EnableVertexAttribArray(locations.texCoord);
    gl.VertexAttribPointer(locations.texCoord, 2, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<void*>(6 * sizeof(float)));
    impl->plainFlags = gl::Buffer::create(gl);
    gl.BindBuffer(GL_ARRAY_BUFFER, impl->plainFlags.id());
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(impl->plainUploaded.size()), impl->plainUploaded.data(), GL_STREAM_DRAW);
    gl.EnableVertexAttribArray(locations.plain);
    gl.VertexAttribPointer(locations.plain, 1, GL_UNSIGNED_BYTE, GL_TRUE, 1, nullptr);
    if (impl->creased) {
      impl->creases = gl::Buffer::create(gl);
      gl.BindBuffer(GL_ARRAY_BUFFER, impl->creases.id());
      gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(creases.size() * sizeof(float)), creases.data(), GL_STATIC_DRAW);
      const GLsizei creaseStride = 9 * sizeof(float);
      gl.EnableVertexAttribArray(locations.creaseA);
      gl.VertexAttribPointer(locations.creaseA, 4, GL_FLOAT, GL_FALSE, creaseStride, nullptr);
      gl.EnableVertexAttribArray(locations.creaseB);
      gl.VertexAttribPointer(locations.creaseB, 4, GL_FLOAT, GL_FALSE, creaseStride,
                             reinterpret_cast<void*>(4 * sizeof(float)));
      gl.EnableVertexAttribArray(locations.creaseKey);
      gl.VertexAttribPointer(locations.creaseKey, 1, GL_FLOAT, GL_FALSE, creaseStride,
                             reinterpret_cast<void*>(8 * sizeof(float)));
    }
  }
  if (std::string raised = errors.raised(); !raised.empty()) return Error{"mesh upload failed: " + raised};
  return Mesh(std::move(impl));
}

struct Texture::Impl {
  gl::Texture texture;
};

Texture::Texture(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Texture::Texture(Texture&&) noexcept = default;
Texture& Texture::operator=(Texture&&) noexcept = default;
Texture::~Texture() = default;
std::uint32_t Texture::id() const { return impl_->texture.id(); }

Result<Texture> Texture::create(const Context& context, const Image& image) {
  if (image.empty() || image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
    return Error{"texture image is empty or malformed"};
  const gl::Functions& gl = context.impl().gl;
  auto impl = std::make_unique<Impl>();
  impl->texture = gl::Texture::create(gl);
  gl::ErrorScope errors(context.impl(), "texture upload");
  {
    auto keptTexture = gl::keepTexture2D(gl);
    auto keptAlignment = gl::keepPixelStore(gl, GL_UNPACK_ALIGNMENT);
    gl.BindTexture(GL_TEXTURE_2D, impl->texture.id());
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Image rows run top to bottom; glTF/OBJ texture coordinates have v = 0 at the top of the
    // image, so uploading rows in order makes (u, v) sample the right texel without a flip.
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  image.pixels.data());
    gl.GenerateMipmap(GL_TEXTURE_2D);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  }
  if (std::string raised = errors.raised(); !raised.empty()) return Error{"texture upload failed: " + raised};
  return Texture(std::move(impl));
}

}  // namespace fdphong
