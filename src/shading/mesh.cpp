#include <fdphong/mesh.hpp>

#include "gl/context_impl.hpp"
#include "gl/handle.hpp"
#include "gl/state_guard.hpp"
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
  impl->indexCount = std::uint32_t(data.indices.size());
  // Clusters of the cluster tier; the index buffer holds each cluster's triangles contiguously.
  std::vector<std::uint32_t> indices;
  impl->clusters = shading::buildClusters(data, indices);
  if (indices.size() != data.indices.size()) {  // never seen: meshoptimizer keeps every triangle
    indices = data.indices;
    impl->clusters = shading::ClusterSet{};
  }
  if (!impl->clusters.clusters.empty()) impl->geometry = {data.positions, data.normals, indices};
  if (!data.seams.empty()) {
    impl->seams.resize(data.seams.size());
    for (std::size_t i = 0; i < data.seams.size(); ++i) impl->seams[i] = data.seams[i] ? 255 : 0;
  }
  impl->plainUploaded = impl->seams;
  impl->plainUploaded.resize(data.positions.size(), 0);
  // Interleaved: position, normal, texcoord (8 floats).
  std::vector<float> interleaved;
  interleaved.reserve(data.positions.size() * 8);
  for (std::size_t i = 0; i < data.positions.size(); ++i) {
    const Vec3& p = data.positions[i];
    const Vec3& n = data.normals[i];
    Vec2 t = data.texCoords.empty() ? Vec2{} : data.texCoords[i];
    interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y});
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
