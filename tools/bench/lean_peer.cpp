#include "lean_peer.hpp"

#include "epoxy_program.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>

namespace fdphong::bench {
namespace {

std::array<float, 16> toFloat(const Mat4& m) {
  std::array<float, 16> out{};
  for (int i = 0; i < 16; ++i) out[std::size_t(i)] = float(m.m[i]);
  return out;
}

// The upper 3x3 of the inverse transpose of the model-view, column-major (as the library's frame
// block computes it, in double, rounded once).
std::array<float, 9> normalMatrix(const Mat4& modelView) {
  const Mat4 n = transpose(inverse(modelView));
  std::array<float, 9> out{};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[std::size_t(c * 3 + r)] = float(n(r, c));
  return out;
}

}  // namespace

Result<std::unique_ptr<LeanPeer>> LeanPeer::create() {
  std::unique_ptr<LeanPeer> peer(new LeanPeer());
  glGenQueries(1, &peer->timeQuery_);
  glGenQueries(1, &peer->primitivesQuery_);
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return Error{"lean peer: GL error " + std::to_string(e) + " at setup"};
  return peer;
}

LeanPeer::~LeanPeer() {
  for (auto& [source, p] : programs_) glDeleteProgram(p.id);
  if (timeQuery_) glDeleteQueries(1, &timeQuery_);
  if (primitivesQuery_) glDeleteQueries(1, &primitivesQuery_);
}

Result<LeanPeer::Program*> LeanPeer::program(const lean::LightSet& lights, const lean::Variant& variant) {
  lean::Sources sources = lean::generateSources(lights, variant);
  std::string key = sources.vertex + '\0' + sources.fragment;
  auto found = programs_.find(key);
  if (found != programs_.end()) return &found->second;
  Result<GLuint> id = buildEpoxyProgram("lean peer (generated shaders)", sources.vertex, sources.fragment);
  if (!id) return Error{id.error()};
  Program p;
  p.id = *id;
  auto at = [&](const std::string& name) { return name.empty() ? -1 : glGetUniformLocation(p.id, name.c_str()); };
  p.modelView = at("uModelView");
  p.projection = at("uProjection");
  p.normalMatrix = at("uNormalMatrix");
  p.ambient = at("uAmbient");
  p.diffuse = at("uDiffuse");
  p.specular = at("uSpecular");
  p.shininess = at("uShininess");
  p.baseColour = at("uBaseColour");
  for (int k = 0; k < lean::kLightKinds; ++k) {
    GroupLocations& g = p.groups[k];
    g.position = at(lean::uniformName(k, "Position"));
    g.colour = at(lean::uniformName(k, "Colour"));
    g.direction = at(lean::uniformName(k, "Direction"));
    g.cone = at(lean::uniformName(k, "Cone"));
    g.attenuation = at(lean::uniformName(k, "Attenuation"));
  }
  if (p.baseColour >= 0) {
    glUseProgram(p.id);
    glUniform1i(p.baseColour, 0);  // texture unit 0
  }
  return &programs_.emplace(std::move(key), p).first->second;
}

// Once per frame and program: the lights are the same for every object of the view.
void LeanPeer::uploadLights(Program& p, const lean::LightSet& lights) const {
  for (int k = 0; k < lean::kLightKinds; ++k) {
    const lean::LightGroup& g = lights.groups[std::size_t(k)];
    if (g.count == 0) continue;
    const GroupLocations& at = p.groups[k];
    glUniform3fv(at.position, g.count, g.position.data());
    glUniform3fv(at.colour, g.count, g.colour.data());
    if (!g.direction.empty()) glUniform3fv(at.direction, g.count, g.direction.data());
    if (!g.cone.empty()) glUniform2fv(at.cone, g.count, g.cone.data());
    if (!g.attenuation.empty()) glUniform3fv(at.attenuation, g.count, g.attenuation.data());
  }
  p.lightsFrame = frame_;
}

Status LeanPeer::draw(const tools::GpuScene& scene, const Camera& camera, const std::vector<Light>& lights,
                      float shininessOverride, bool perPixel, Stats& stats) {
  ++frame_;
  stats = Stats{};
  const lean::LightSet packed = lean::packLights(lights, camera.view);
  const std::array<float, 16> projection = toFloat(camera.projection);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glCullFace(GL_BACK);
  glActiveTexture(GL_TEXTURE0);
  glBeginQuery(GL_TIME_ELAPSED, timeQuery_);
  glBeginQuery(GL_PRIMITIVES_GENERATED, primitivesQuery_);
  Status status = Status::success();
  for (std::size_t i = 0; i < scene.meshes.size() && status; ++i) {
    const Mesh& mesh = scene.meshes[i];
    if (mesh.indexCount() == 0) continue;
    Material m = scene.materials[i];
    if (shininessOverride > 0) m.shininess = shininessOverride;
    lean::Variant variant{perPixel, m.baseColourTexture != 0, m.twoSided};
    Result<Program*> found = program(packed, variant);
    if (!found) {
      status = Error{found.error()};
      break;
    }
    Program& p = **found;
    glUseProgram(p.id);
    if (p.lightsFrame != frame_) {
      glUniformMatrix4fv(p.projection, 1, GL_FALSE, projection.data());
      uploadLights(p, packed);
    }
    const Mat4 modelView = camera.view * scene.transforms[i];
    glUniformMatrix4fv(p.modelView, 1, GL_FALSE, toFloat(modelView).data());
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, normalMatrix(modelView).data());
    glUniform3f(p.ambient, m.ambient.x, m.ambient.y, m.ambient.z);
    glUniform3f(p.diffuse, m.diffuse.x, m.diffuse.y, m.diffuse.z);
    glUniform3f(p.specular, m.specular.x, m.specular.y, m.specular.z);
    glUniform1f(p.shininess, m.shininess);
    if (variant.textured) glBindTexture(GL_TEXTURE_2D, m.baseColourTexture);
    if (m.twoSided)
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);
    glBindVertexArray(mesh.vertexArray());
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.indexCount()), GL_UNSIGNED_INT, nullptr);
    stats.patches += mesh.indexCount() / 3;
    ++stats.drawCalls;
  }
  glEndQuery(GL_PRIMITIVES_GENERATED);
  glEndQuery(GL_TIME_ELAPSED);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
  if (!status) return status;
  GLuint64 elapsed = 0, primitives = 0;
  glGetQueryObjectui64v(timeQuery_, GL_QUERY_RESULT, &elapsed);
  glGetQueryObjectui64v(primitivesQuery_, GL_QUERY_RESULT, &primitives);
  stats.gpuMilliseconds = double(elapsed) * 1e-6;
  stats.primitivesGenerated = primitives;
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return Error{"lean peer: GL error " + std::to_string(e) + " in draw"};
  return Status::success();
}

}  // namespace fdphong::bench
