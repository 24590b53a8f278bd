#include "cpu_recursive.hpp"

#include "epoxy_program.hpp"

#include <fdphong/reference/subdivision.hpp>

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <string>

namespace fdphong::bench {
namespace {

std::vector<int> primeFactors(int n) {
  std::vector<int> f;
  for (int p = 2; n > 1; ++p)
    while (n % p == 0) {
      f.push_back(p);
      n /= p;
    }
  return f;  // ascending: smallest split first, as fdphong::reference does
}

int latticeSlot(int r, int s) { return r * (r + 1) / 2 + s; }

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

const char* kVertexShader = R"(#version 410 core
layout(location = 0) in vec4 clipPosition;
layout(location = 1) in vec3 litDiffuse;
layout(location = 2) in vec3 litSpecular;
out vec3 vDiffuse;
out vec3 vSpecular;
void main() {
  vDiffuse = litDiffuse;
  vSpecular = litSpecular;
  gl_Position = clipPosition;
}
)";

// Same combine as fdphong's colour.frag for an untextured material with linear output.
const char* kFragmentShader = R"(#version 410 core
in vec3 vDiffuse;
in vec3 vSpecular;
out vec4 colour;
void main() { colour = vec4(clamp(vDiffuse + vSpecular, 0.0, 1.0), 1.0); }
)";

}  // namespace

RecursiveSubdivider::RecursiveSubdivider(int level) : level_(level), factors_(primeFactors(level)) {}

std::size_t RecursiveSubdivider::run(const InputVertex& a, const InputVertex& b, const InputVertex& c,
                                     const CpuLighting& lighting, const Mat4& projection,
                                     std::vector<CpuVertex>& vertices, std::vector<std::uint32_t>& indices) {
  const std::uint32_t base = std::uint32_t(vertices.size());
  scratch_.clear();
  auto emit = [&](const InputVertex& v) {
    LitColour lit = lighting.light(v.eye, v.normal);
    Vec4 clip = projection * Vec4{v.eye[0], v.eye[1], v.eye[2], 1.0f};
    vertices.push_back(CpuVertex{{clip.x, clip.y, clip.z, clip.w},
                                 {lit.diffuse[0], lit.diffuse[1], lit.diffuse[2]},
                                 {lit.specular[0], lit.specular[1], lit.specular[2]}});
    scratch_.push_back(v);
    return std::uint32_t(scratch_.size() - 1);
  };
  std::uint32_t v0 = emit(a), v1 = emit(b), v2 = emit(c);
  if (factors_.empty()) {
    indices.insert(indices.end(), {base + v0, base + v1, base + v2});
    return 3;
  }
  stack_.clear();
  stack_.push_back(Node{{v0, v1, v2}, 0});
  std::array<std::uint32_t, 64 * 65 / 2 + 64> q{};
  while (!stack_.empty()) {
    Node t = stack_.back();  // pop: its three vertex records are read
    stack_.pop_back();
    const int p = factors_[std::size_t(t.depth)];
    const float inv = 1.0f / float(p);
    // The p-section points Q(r, s) = v0 + (r/p)(v1 - v0) + (s/p)(v2 - v1), 0 <= s <= r <= p.
    for (int r = 0; r <= p; ++r)
      for (int s = 0; s <= r; ++s) {
        std::size_t slot = std::size_t(latticeSlot(r, s));
        if (r == 0) {
          q[slot] = t.v[0];
          continue;
        }
        if (r == p && s == 0) {
          q[slot] = t.v[1];
          continue;
        }
        if (r == p && s == p) {
          q[slot] = t.v[2];
          continue;
        }
        const InputVertex& x = scratch_[t.v[0]];
        const InputVertex& y = scratch_[t.v[1]];
        const InputVertex& z = scratch_[t.v[2]];
        const float w0 = float(p - r) * inv, w1 = float(r - s) * inv, w2 = float(s) * inv;
        InputVertex g;
        for (int k = 0; k < 3; ++k) {
          g.eye[k] = w0 * x.eye[k] + w1 * y.eye[k] + w2 * z.eye[k];
          g.normal[k] = w0 * x.normal[k] + w1 * y.normal[k] + w2 * z.normal[k];
        }
        q[slot] = emit(g);  // generated: projected and lit once, written once
      }
    const bool leaf = std::size_t(t.depth) + 1 == factors_.size();
    auto child = [&](int r0, int s0, int r1, int s1, int r2, int s2) {
      std::uint32_t c0 = q[std::size_t(latticeSlot(r0, s0))], c1 = q[std::size_t(latticeSlot(r1, s1))],
                    c2 = q[std::size_t(latticeSlot(r2, s2))];
      if (leaf)
        indices.insert(indices.end(), {base + c0, base + c1, base + c2});
      else
        stack_.push_back(Node{{c0, c1, c2}, t.depth + 1});  // push: three vertex records written
    };
    for (int r = 0; r < p; ++r)
      for (int s = 0; s <= r; ++s) {
        child(r, s, r + 1, s, r + 1, s + 1);  // upward U(r, s)
        if (s < r) child(r, s, r + 1, s + 1, r, s + 1);  // downward D(r, s)
      }
  }
  return scratch_.size();
}

std::string checkAgainstReference(int level) {
  using namespace fdphong::reference;
  SubdivisionVertex ra, rb, rc;
  ra.eye = {0.1, 0.2, -3.0};
  rb.eye = {1.3, -0.4, -2.5};
  rc.eye = {0.7, 1.1, -4.0};
  SubdivisionResult expected = RecursiveSubdivision(level).run(ra, rb, rc);
  RecursiveSubdivider mine(level);
  CpuLighting unlit;  // no lights; identity projection: clip xyz is the eye position
  std::vector<CpuVertex> vertices;
  std::vector<std::uint32_t> indices;
  auto in = [](const SubdivisionVertex& v) {
    return RecursiveSubdivider::InputVertex{{float(v.eye[0]), float(v.eye[1]), float(v.eye[2])}, {0, 0, 1}};
  };
  mine.run(in(ra), in(rb), in(rc), unlit, Mat4::identity(), vertices, indices);
  if (indices.size() != expected.triangles.size() * 3)
    return "level " + std::to_string(level) + ": " + std::to_string(indices.size() / 3) + " triangles, reference " +
           std::to_string(expected.triangles.size());
  // Same triangles as sets of points, compared by sorted centroids.
  std::vector<std::array<double, 3>> got, want;
  for (std::size_t t = 0; t < indices.size(); t += 3) {
    std::array<double, 3> c{};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) c[std::size_t(d)] += double(vertices[indices[t + std::size_t(k)]].clip[d]) / 3.0;
    got.push_back(c);
  }
  for (const auto& tri : expected.triangles) {
    std::array<double, 3> c{};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d)
        c[std::size_t(d)] += expected.vertices[std::size_t(tri[std::size_t(k)])].eye[std::size_t(d)] / 3.0;
    want.push_back(c);
  }
  // Every centroid must match one of the reference's (ties in any sort order make sorting unsafe).
  std::vector<bool> used(want.size(), false);
  for (const auto& g : got) {
    bool matched = false;
    for (std::size_t i = 0; i < want.size() && !matched; ++i) {
      if (used[i]) continue;
      double d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(g[std::size_t(k)] - want[i][std::size_t(k)]));
      if (d <= 1e-4) matched = used[i] = true;
    }
    if (!matched) return "level " + std::to_string(level) + ": a triangle is not one of fdphong::reference's";
  }
  return {};
}

Result<std::unique_ptr<CpuRecursivePeer>> CpuRecursivePeer::create() {
  std::unique_ptr<CpuRecursivePeer> peer(new CpuRecursivePeer());
  Result<std::uint32_t> program = buildEpoxyProgram("CPU peer (pass-through program)", kVertexShader, kFragmentShader);
  if (!program) return Error{program.error()};
  peer->program_ = *program;
  glGenVertexArrays(1, &peer->vao_);
  glGenBuffers(1, &peer->vertexBuffer_);
  glGenBuffers(1, &peer->indexBuffer_);
  glGenQueries(1, &peer->timeQuery_);
  glBindVertexArray(peer->vao_);
  glBindBuffer(GL_ARRAY_BUFFER, peer->vertexBuffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, peer->indexBuffer_);
  const GLsizei stride = sizeof(CpuVertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(CpuVertex, clip)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(CpuVertex, diffuse)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(CpuVertex, specular)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return Error{"CPU peer: GL error " + std::to_string(e) + " at setup"};
  return peer;
}

CpuRecursivePeer::~CpuRecursivePeer() {
  if (timeQuery_) glDeleteQueries(1, &timeQuery_);
  if (indexBuffer_) glDeleteBuffers(1, &indexBuffer_);
  if (vertexBuffer_) glDeleteBuffers(1, &vertexBuffer_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (program_) glDeleteProgram(program_);
}

Status CpuRecursivePeer::draw(const io::Scene& scene, const Camera& camera, const std::vector<Light>& lights,
                              float shininessOverride, int level, Stats& stats, CpuFrameTimes& times) {
  auto start = std::chrono::steady_clock::now();
  if (!subdivider_ || subdivider_->level() != level) subdivider_ = std::make_unique<RecursiveSubdivider>(level);
  lighting_.setLights(lights, camera.view);
  vertices_.clear();
  indices_.clear();
  stats = Stats{};
  bool twoSided = false;
  std::vector<RecursiveSubdivider::InputVertex> eye;
  for (const io::SceneObject& o : scene.objects) {
    Material m = o.material;
    if (shininessOverride > 0) m.shininess = shininessOverride;
    twoSided = twoSided || m.twoSided;
    lighting_.setMaterial(m, ReflectionModel::Phong);
    Mat4 modelView = camera.view * o.transform;
    Mat4 normalMatrix = transpose(inverse(modelView));
    // The base vertices to eye space once (the vertex stage of the CPU path).
    eye.resize(o.mesh.positions.size());
    for (std::size_t i = 0; i < eye.size(); ++i) {
      const Vec3& p = o.mesh.positions[i];
      const Vec3& n = o.mesh.normals[i];
      Vec4 pe = modelView * Vec4{p.x, p.y, p.z, 1};
      Vec4 ne = normalMatrix * Vec4{n.x, n.y, n.z, 0};
      eye[i] = {{pe.x, pe.y, pe.z}, {ne.x, ne.y, ne.z}};
    }
    const auto& idx = o.mesh.indices;
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3)
      subdivider_->run(eye[idx[t]], eye[idx[t + 1]], eye[idx[t + 2]], lighting_, camera.projection, vertices_,
                       indices_);
    stats.patches += idx.size() / 3;
  }
  times.generateMs = msSince(start);
  auto submit = std::chrono::steady_clock::now();

  glBeginQuery(GL_TIME_ELAPSED, timeQuery_);
  glUseProgram(program_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices_.size() * sizeof(CpuVertex)), vertices_.data(), GL_STREAM_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices_.size() * sizeof(std::uint32_t)), indices_.data(),
               GL_STREAM_DRAW);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  // As fdphong's Phong, Gouraud and conventional TES: back faces culled by the rasteriser.
  if (twoSided)
    glDisable(GL_CULL_FACE);
  else
    glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDrawElements(GL_TRIANGLES, GLsizei(indices_.size()), GL_UNSIGNED_INT, nullptr);
  glEndQuery(GL_TIME_ELAPSED);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(0);
  times.submitMs = msSince(submit);
  GLuint64 elapsed = 0;
  glGetQueryObjectui64v(timeQuery_, GL_QUERY_RESULT, &elapsed);
  stats.gpuMilliseconds = double(elapsed) * 1e-6;
  stats.primitivesGenerated = indices_.size() / 3;
  stats.patchesSubdivided = stats.patches;
  stats.drawCalls = 1;
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return Error{"CPU peer: GL error " + std::to_string(e) + " in draw"};
  return Status::success();
}

}  // namespace fdphong::bench
