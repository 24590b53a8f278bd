// A host's point of view on fdphong's binding points: the host keeps an atomic counter buffer and
// a uniform buffer of its own at binding 0 and asks fdphong to use atomic-counter binding 3 and
// uniform binding 5. fdphong's patch statistics must be what they are with the default bindings,
// and the host's buffers must keep their contents and their bindings. Exit 0 when all holds.
#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <fdphong/fdphong.hpp>

#include <cstdio>
#include <cstring>

namespace {

int failures = 0;
void check(bool ok, const char* what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
  failures += ok ? 0 : 1;
}

struct Counts {
  unsigned long long patches, back, frustum, whole, subdivided;
  bool measured;
};

Counts draw(const fdphong::Context& context, GLuint vao, std::uint32_t atomicBinding, std::uint32_t uniformBinding) {
  fdphong::Config config;  // subdivision, level 4, H-test, culling
  config.atomicCounterBinding = atomicBinding;
  config.uniformBinding = uniformBinding;
  auto renderer = fdphong::Renderer::create(context, config);
  if (!renderer) {
    std::fprintf(stderr, "%s\n", renderer.error().c_str());
    return {};
  }
  fdphong::Camera camera;
  camera.view = fdphong::lookAt({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
  camera.projection = fdphong::perspective(0.9f, 1.0f, 0.1f, 10.0f);
  renderer->setCamera(camera);
  fdphong::Light light;
  light.position = {0, 0, 3};  // on the axis: the highlight sits on the front triangle
  (void)renderer->setLights({light});
  fdphong::Status drawn = renderer->drawVertexArray(vao, 9, 4);
  if (!drawn) std::fprintf(stderr, "%s\n", drawn.error().c_str());
  const fdphong::Stats& s = renderer->stats();
  return {s.patches,      s.patchesCulledBackFace, s.patchesCulledFrustum,
          s.patchesWhole, s.patchesSubdivided,     s.patchCountsMeasured};
}

}  // namespace

int main() {
  auto getDisplay = (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  EGLDisplay dpy = getDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  eglInitialize(dpy, nullptr, nullptr);
  eglBindAPI(EGL_OPENGL_API);
  const EGLint attribs[] = {
      EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx);

  GLuint fbo, colour, depth, vao, vbo, ibo;
  glGenTextures(1, &colour);
  glBindTexture(GL_TEXTURE_2D, colour);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 64, 64);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  glViewport(0, 0, 64, 64);
  // Three triangles: one facing the eye, one facing away, one off-screen to the right.
  const float vertices[] = {-1, -1, 0,    0, 0, 1, 1,  -1, 0,    0, 0, 1, 0,  1,  0,    0, 0, 1,
                            -1, -1, 0.5f, 0, 0, 1, 0,  1,  0.5f, 0, 0, 1, 1,  -1, 0.5f, 0, 0, 1,
                            20, -1, 0,    0, 0, 1, 22, -1, 0,    0, 0, 1, 21, 1,  0,    0, 0, 1};
  const unsigned int indices[] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof vertices, vertices, GL_STATIC_DRAW);
  glGenBuffers(1, &ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, (void*)12);
  glBindVertexArray(0);

  auto context = fdphong::Context::create(eglGetProcAddress);
  if (!context) {
    std::fprintf(stderr, "%s\n", context.error().c_str());
    return 1;
  }
  Counts defaults = draw(*context, vao, 0, 0);

  // The host's own buffers at binding 0, with contents it will check.
  const GLuint sentinel[4] = {0xdeadbeefu, 7u, 11u, 13u};
  GLuint hostCounters, hostUniforms;
  glGenBuffers(1, &hostCounters);
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, hostCounters);
  glBufferData(GL_ATOMIC_COUNTER_BUFFER, sizeof sentinel, sentinel, GL_DYNAMIC_DRAW);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, hostCounters);
  glGenBuffers(1, &hostUniforms);
  glBindBuffer(GL_UNIFORM_BUFFER, hostUniforms);
  glBufferData(GL_UNIFORM_BUFFER, sizeof sentinel, sentinel, GL_DYNAMIC_DRAW);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, hostUniforms);

  Counts moved = draw(*context, vao, 3, 5);

  std::printf("defaults: %llu patches, %llu back, %llu frustum, %llu whole, %llu subdivided\n", defaults.patches,
              defaults.back, defaults.frustum, defaults.whole, defaults.subdivided);
  std::printf("bindings 3/5: %llu patches, %llu back, %llu frustum, %llu whole, %llu subdivided\n", moved.patches,
              moved.back, moved.frustum, moved.whole, moved.subdivided);
  check(defaults.measured && moved.measured, "patch counters measured in both runs");
  check(
      defaults.patches == 3 && defaults.back == 1 && defaults.frustum == 1 && defaults.whole + defaults.subdivided == 1,
      "default bindings: 1 back-facing, 1 off-screen, 1 drawn");
  check(moved.back == defaults.back && moved.frustum == defaults.frustum && moved.whole == defaults.whole &&
            moved.subdivided == defaults.subdivided,
        "atomic-counter binding 3, uniform binding 5: the same statistics");

  GLuint after[4] = {};
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, hostCounters);
  glGetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof after, after);
  check(std::memcmp(after, sentinel, sizeof after) == 0, "the host's atomic counter buffer at binding 0 is untouched");
  glBindBuffer(GL_UNIFORM_BUFFER, hostUniforms);
  glGetBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof after, after);
  check(std::memcmp(after, sentinel, sizeof after) == 0, "the host's uniform buffer at binding 0 is untouched");
  GLint bound = 0;
  glGetIntegeri_v(GL_ATOMIC_COUNTER_BUFFER_BINDING, 0, &bound);
  check(GLuint(bound) == hostCounters, "binding 0 still holds the host's atomic counter buffer");
  glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, 0, &bound);
  check(GLuint(bound) == hostUniforms, "binding 0 still holds the host's uniform buffer");
  return failures == 0 ? 0 : 1;
}
