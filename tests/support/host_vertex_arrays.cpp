#include "host_vertex_arrays.hpp"

#include "gl/context_impl.hpp"

#include <vector>

namespace fdphong::testing {
namespace {

const gl::Functions& G() { return context().impl().gl; }

// Position, normal, texture coordinate: 8 floats a vertex (the last two 0 without coordinates).
constexpr GLsizei kStride = 8 * sizeof(float);

// Points the bound VAO's attributes at `vertices`.
void bindAttributes(GLuint vertices, bool texCoords) {
  const gl::Functions& g = G();
  g.BindBuffer(GL_ARRAY_BUFFER, vertices);
  g.EnableVertexAttribArray(0);
  g.EnableVertexAttribArray(1);
  if (texCoords) g.EnableVertexAttribArray(2);
  g.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
  g.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride, reinterpret_cast<void*>(3 * sizeof(float)));
  g.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, kStride, reinterpret_cast<void*>(6 * sizeof(float)));
}

void makeIndexed(gl::VertexArray& vao, gl::Buffer& elements, const HostVertexArrays& host, const void* data,
                 std::size_t bytes) {
  const gl::Functions& g = G();
  vao = gl::VertexArray::create(g);
  elements = gl::Buffer::create(g);
  g.BindVertexArray(vao.id());
  g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements.id());
  g.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
  bindAttributes(host.vertices.id(), host.texCoords);
  g.BindVertexArray(0);
}

}  // namespace

GLuint HostVertexArrays::vertexArray(int indexSize) const {
  return indexSize == 1 ? vao8.id() : indexSize == 2 ? vao16.id() : vao32.id();
}

HostVertexArrays hostVertexArrays(const MeshData& m) {
  const gl::Functions& g = G();
  HostVertexArrays h;
  EXPECT_LE(m.positions.size(), 256u) << "8-bit indices cannot reach every vertex";
  EXPECT_EQ(m.normals.size(), m.positions.size());
  h.indexCount = std::uint32_t(m.indices.size());
  h.texCoords = m.texCoords.size() == m.positions.size();
  std::vector<float> interleaved;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec2 uv = h.texCoords ? m.texCoords[i] : Vec2{0, 0};
    interleaved.insert(interleaved.end(), {m.positions[i].x, m.positions[i].y, m.positions[i].z, m.normals[i].x,
                                           m.normals[i].y, m.normals[i].z, uv.x, uv.y});
  }
  h.vertices = gl::Buffer::create(g);
  g.BindBuffer(GL_ARRAY_BUFFER, h.vertices.id());
  g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(interleaved.size() * sizeof(float)), interleaved.data(), GL_STATIC_DRAW);
  const std::vector<std::uint8_t> i8(m.indices.begin(), m.indices.end());
  const std::vector<std::uint16_t> i16(m.indices.begin(), m.indices.end());
  makeIndexed(h.vao8, h.elements8, h, i8.data(), i8.size());
  makeIndexed(h.vao16, h.elements16, h, i16.data(), i16.size() * 2);
  makeIndexed(h.vao32, h.elements32, h, m.indices.data(), m.indices.size() * 4);
  g.BindBuffer(GL_ARRAY_BUFFER, 0);
  return h;
}

gl::VertexArray vertexArrayWithoutElements(const HostVertexArrays& host) {
  const gl::Functions& g = G();
  gl::VertexArray vao = gl::VertexArray::create(g);
  g.BindVertexArray(vao.id());
  bindAttributes(host.vertices.id(), host.texCoords);
  g.BindVertexArray(0);
  g.BindBuffer(GL_ARRAY_BUFFER, 0);
  return vao;
}

}  // namespace fdphong::testing
