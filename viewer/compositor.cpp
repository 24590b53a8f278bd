#include "compositor.hpp"

#include <epoxy/gl.h>

#include <cstring>
#include <vector>

namespace fdphong::viewer {

const std::array<Vec3, kHeatStops>& heatStops() {
  // dark blue (no error) -> blue -> green -> yellow -> red (full scale and above)
  static const std::array<Vec3, kHeatStops> stops = {Vec3{0.03f, 0.04f, 0.20f}, Vec3{0.10f, 0.35f, 0.95f},
                                                     Vec3{0.10f, 0.85f, 0.40f}, Vec3{0.98f, 0.90f, 0.10f},
                                                     Vec3{0.95f, 0.12f, 0.08f}};
  return stops;
}

namespace {
// Stage texts without #version: the program assembly puts "#version 330 core" first.
const char* kVertex = R"(void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* kFragment = R"(uniform sampler2D currentImage;
uniform sampler2D referenceImage;
uniform sampler2D wireImage;
uniform int view;          // 0 shaded, 1 split, 2 heatmap
uniform float splitX;
uniform float fullScale;   // error in 1/255 units at the last stop
uniform int wire;
uniform vec4 wireColour;   // rgb, opacity
uniform vec3 background;
uniform vec3 stops[5];
out vec4 colour;

vec3 ramp(float t) {
  float x = clamp(t, 0.0, 1.0) * 4.0;
  int i = min(int(x), 3);
  return mix(stops[i], stops[i + 1], x - float(i));
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 current = texelFetch(currentImage, p, 0);
  vec3 c = current.rgb;
  bool overlay = wire != 0;
  if (view == 1) {
    if (gl_FragCoord.x < splitX) {
      c = texelFetch(referenceImage, p, 0).rgb;
      overlay = false;
    }
    if (abs(gl_FragCoord.x - splitX) < 1.0) c = vec3(0.95);
  } else if (view == 2) {
    vec4 reference = texelFetch(referenceImage, p, 0);
    bool a = current.a > 0.0, b = reference.a > 0.0;
    if (!a && !b) {
      c = background * 0.6;
    } else if (a != b) {
      c = stops[4];  // covered in one image only: as bad as it gets
    } else {
      vec3 d = abs(current.rgb - reference.rgb) * 255.0;
      float e = max(d.r, max(d.g, d.b));
      c = ramp(floor(e + 0.5) / fullScale);
    }
  }
  if (overlay) c = mix(c, wireColour.rgb, texelFetch(wireImage, p, 0).a * wireColour.a);
  colour = vec4(c, 1.0);
}
)";
}  // namespace

Compositor::~Compositor() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

bool Compositor::init(const Context& context, std::string& error) {
  ShaderProgramDescription description;
  description.name = "viewer composite";
  description.glslVersion = 330;
  description.stages = {{ShaderStage::Vertex, "viewer/composite.vert", kVertex},
                        {ShaderStage::Fragment, "viewer/composite.frag", kFragment}};
  Result<ShaderProgram> built = ShaderProgram::build(context, description);
  if (!built) {
    error = built.error();
    return false;
  }
  program_.emplace(std::move(built).value());
  const GLuint program = program_->id();
  glUseProgram(program);
  glUniform1i(glGetUniformLocation(program, "currentImage"), 0);
  glUniform1i(glGetUniformLocation(program, "referenceImage"), 1);
  glUniform1i(glGetUniformLocation(program, "wireImage"), 2);
  uView_ = glGetUniformLocation(program, "view");
  uSplit_ = glGetUniformLocation(program, "splitX");
  uScale_ = glGetUniformLocation(program, "fullScale");
  uWire_ = glGetUniformLocation(program, "wire");
  uWireColour_ = glGetUniformLocation(program, "wireColour");
  uBackground_ = glGetUniformLocation(program, "background");
  uStops_ = glGetUniformLocation(program, "stops");
  float stops[kHeatStops * 3];
  for (int i = 0; i < kHeatStops; ++i) {
    stops[i * 3 + 0] = heatStops()[std::size_t(i)].x;
    stops[i * 3 + 1] = heatStops()[std::size_t(i)].y;
    stops[i * 3 + 2] = heatStops()[std::size_t(i)].z;
  }
  glUniform3fv(uStops_, kHeatStops, stops);
  glUseProgram(0);
  glGenVertexArrays(1, &vao_);
  return true;
}

void Compositor::bindWindow(int width, int height, Vec3 background) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(background.x, background.y, background.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Compositor::composite(const CompositeParams& p) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, p.width, p.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glUseProgram(program_->id());
  glUniform1i(uView_, p.view);
  glUniform1f(uSplit_, p.splitX);
  glUniform1f(uScale_, p.heatFullScale > 0 ? p.heatFullScale : 1.0f);
  glUniform1i(uWire_, p.wire != 0 ? 1 : 0);
  glUniform4f(uWireColour_, p.wireColour.x, p.wireColour.y, p.wireColour.z, p.wireOpacity);
  glUniform3f(uBackground_, p.background.x, p.background.y, p.background.z);
  const std::uint32_t textures[3] = {p.current, p.reference ? p.reference : p.current, p.wire ? p.wire : p.current};
  for (unsigned i = 0; i < 3; ++i) {
    glActiveTexture(GL_TEXTURE0 + i);
    glBindTexture(GL_TEXTURE_2D, textures[i]);
  }
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  for (unsigned i = 3; i-- > 0;) {
    glActiveTexture(GL_TEXTURE0 + i);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  glUseProgram(0);
}

void Compositor::prepareWirePass(std::uint32_t from, std::uint32_t to, int width, int height) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, to);
  glViewport(0, 0, width, height);
  const GLfloat clear[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, clear);
}

void Compositor::lineOffset(bool on) {
  if (on) {
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -4.0f);
  } else {
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(0.0f, 0.0f);
  }
}

Image Compositor::readWindow(int width, int height) {
  Image image(width, height);
  std::vector<std::uint8_t> rows(image.pixels.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = std::size_t(width) * 4;
  for (int y = 0; y < height; ++y)
    std::memcpy(image.at(0, y), rows.data() + std::size_t(height - 1 - y) * stride, stride);
  return image;
}

std::string Compositor::glString(unsigned name) {
  const GLubyte* s = glGetString(GLenum(name));
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace fdphong::viewer
