// A mesh as a host would hand it to Renderer::drawVertexArray: the host's own interleaved vertex
// buffer and VAOs (attributes at the default AttributeLocations), one VAO per index size, with
// GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT and GL_UNSIGNED_INT element buffers of the same indices.
// Uses the library's private GL wrappers: for GL tests only (they have src/ on the include path).
#pragma once

#include "gl_fixture.hpp"

#include "gl/handle.hpp"

#include <cstdint>

namespace fdphong::testing {

struct HostVertexArrays {
  gl::Buffer vertices, elements8, elements16, elements32;
  gl::VertexArray vao8, vao16, vao32;
  std::uint32_t indexCount = 0;
  bool texCoords = false;  ///< the mesh has texture coordinates (else attribute 2 stays disabled)

  /// The VAO whose element buffer holds indices of `indexSize` bytes (1, 2 or 4).
  GLuint vertexArray(int indexSize) const;
};

/// Uploads `mesh` (normals required; at most 256 vertices, so every index fits a byte: the test
/// fails otherwise). Leaves the VAO and GL_ARRAY_BUFFER bindings at 0.
HostVertexArrays hostVertexArrays(const MeshData& mesh);

/// A VAO that reads `host.vertices` like the others but has no element buffer (a host's mistake).
gl::VertexArray vertexArrayWithoutElements(const HostVertexArrays& host);

}  // namespace fdphong::testing
