#include "gl/context_impl.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

namespace fdphong {
namespace {

std::string glString(const gl::Functions& gl, GLenum name) {
  const GLubyte* s = gl.GetString(name);
  return s ? reinterpret_cast<const char*>(s) : std::string();
}

bool hasExtension(const gl::Functions& gl, const char* name) {
  GLint count = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const GLubyte* e = gl.GetStringi(GL_EXTENSIONS, GLuint(i));
    if (e && std::strcmp(reinterpret_cast<const char*>(e), name) == 0) return true;
  }
  return false;
}

void APIENTRY debugCallback(GLenum, GLenum type, GLuint, GLenum severity, GLsizei length, const GLchar* message,
                            const void* user) {
  auto* impl = const_cast<Context::Impl*>(static_cast<const Context::Impl*>(user));
  if (type == GL_DEBUG_TYPE_ERROR) ++impl->debugErrors;
  LogLevel level = type == GL_DEBUG_TYPE_ERROR                  ? LogLevel::Error
                   : severity == GL_DEBUG_SEVERITY_NOTIFICATION ? LogLevel::Debug
                                                                : LogLevel::Warning;
  std::string text = "GL debug: ";
  text.append(message, length < 0 ? std::strlen(message) : std::size_t(length));
  impl->log(level, text);
}

// Reads an implementation limit; false (and the error it raised consumed: it is fdphong's own
// query, not the host's) when the driver refuses it.
bool readLimit(const Context::Impl& impl, GLenum name, int& value) {
  impl.gl.GetIntegerv(name, &value);
  return impl.readErrors().empty();
}

}  // namespace

Context::Context(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Context::Context(Context&&) noexcept = default;
Context& Context::operator=(Context&&) noexcept = default;
Context::~Context() {
  if (impl_ && impl_->options.debugOutput && impl_->gl.DebugMessageCallback)
    impl_->gl.DebugMessageCallback(nullptr, nullptr);
}

Result<Context> Context::create(const GetProcAddress& getProcAddress, ContextOptions options) {
  auto impl = std::make_unique<Impl>();
  impl->options = std::move(options);
  gl::Functions& gl = impl->gl;
  // GetString alone first, so a too-old context is reported by its version, not by missing names.
  gl.GetString = getProcAddress ? reinterpret_cast<PFNGLGETSTRINGPROC>(getProcAddress("glGetString")) : nullptr;
  if (!gl.GetString) return Error{"no current GL context (glGetString could not be loaded)"};
  ContextInfo& info = impl->info;
  info.renderer = glString(gl, GL_RENDERER);
  info.vendor = glString(gl, GL_VENDOR);
  info.version = glString(gl, GL_VERSION);
  if (info.version.empty()) return Error{"no current GL context (GL_VERSION is empty)"};
  // "4.5 (Core Profile) Mesa 22.3.6", "OpenGL ES 3.2 Mesa ...": take the first two numbers.
  const char* v = info.version.c_str();
  bool es = info.version.rfind("OpenGL ES", 0) == 0;
  while (*v && (*v < '0' || *v > '9')) ++v;
  if (std::sscanf(v, "%d.%d", &info.majorVersion, &info.minorVersion) != 2)
    return Error{"cannot parse GL_VERSION \"" + info.version + "\""};
  const std::string who = "renderer \"" + info.renderer + "\", GL_VERSION \"" + info.version + "\"";
  if (es || info.majorVersion < 4)
    return Error{"fdphong needs desktop OpenGL 4.0 or later with tessellation shaders; this context is " + who};

  if (Status loaded = gl::loadFunctions(gl, getProcAddress); !loaded) return Error{loaded.error() + " (" + who + ")"};
  gl::ErrorScope scope(*impl, "Context::create");

  gl.GetIntegerv(GL_MAX_TESS_GEN_LEVEL, &info.maxTessGenLevel);
  gl.GetIntegerv(GL_MAX_PATCH_VERTICES, &info.maxPatchVertices);
  gl.GetIntegerv(GL_MAX_UNIFORM_BUFFER_BINDINGS, &info.maxUniformBufferBindings);
  gl.GetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &info.maxCombinedTextureImageUnits);
  gl.GetIntegerv(GL_MAX_VERTEX_ATTRIBS, &info.maxVertexAttribs);
  if (!scope.raised().empty() || info.maxTessGenLevel < 1 || info.maxPatchVertices < 3)
    return Error{"tessellation shaders are not available (GL_MAX_TESS_GEN_LEVEL unreadable) on " + who};
  int version = info.majorVersion * 10 + info.minorVersion;
  info.pipelineStatistics = version >= 46 || hasExtension(gl, "GL_ARB_pipeline_statistics_query");
  info.atomicCounters = version >= 42 || hasExtension(gl, "GL_ARB_shader_atomic_counters");
  if (info.atomicCounters &&
      !readLimit(*impl, GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS, info.maxAtomicCounterBufferBindings))
    info.atomicCounters = false;  // advertised but unreadable: treat as absent
  info.debugOutput = (version >= 43 || hasExtension(gl, "GL_KHR_debug")) && gl.DebugMessageCallback;
  info.softwareRenderer =
      info.renderer.find("llvmpipe") != std::string::npos || info.renderer.find("softpipe") != std::string::npos;
  // Mesa's gallium draw module (draw_tess.c) stores the evaluation stage's output connectivity as
  // uint16_t indices per run: more than 65536 generated vertices in one run wrap and misdraw.
  info.maxTessellatedVerticesPerRun = info.softwareRenderer ? 65536u : 0u;
  if (impl->options.tessellatedVerticesPerRun >= 0)
    info.maxTessellatedVerticesPerRun =
        std::uint32_t(std::min<std::int64_t>(impl->options.tessellatedVerticesPerRun, 0xffffffff));

  if (impl->options.debugOutput && info.debugOutput) {
    gl.Enable(GL_DEBUG_OUTPUT);
    gl.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    gl.DebugMessageCallback(debugCallback, impl.get());
  }
  return Context(std::move(impl));
}

const ContextInfo& Context::info() const { return impl_->info; }
void Context::log(LogLevel level, std::string_view message) const { impl_->log(level, message); }
int Context::debugErrorCount() const { return impl_->debugErrors; }
void Context::finish() const { impl_->gl.Finish(); }

std::string Context::drainErrors() const { return impl_->drainErrors(); }

std::string Context::Impl::drainErrors() const {
  std::string errors = std::move(hostErrors);
  hostErrors.clear();
  std::string now = readErrors();
  if (!errors.empty() && !now.empty()) errors += ", ";
  return errors + now;
}

gl::ErrorScope::ErrorScope(const Context::Impl& context, const char* operation) : context_(context) {
  std::string pending = context.readErrors();
  if (pending.empty()) return;
  context.log(LogLevel::Warning, std::string("GL error(s) pending before fdphong's ") + operation + ": " + pending +
                                     " (raised by the host's calls, not fdphong's; kept for Context::drainErrors())");
  if (context.hostErrors.size() > 4096) return;  // a host that never drains: the log has them
  if (!context.hostErrors.empty()) context.hostErrors += ", ";
  context.hostErrors += pending;
}

std::string Context::Impl::readErrors() const {
  std::string errors;
  for (int i = 0; i < 32; ++i) {
    GLenum e = gl.GetError();
    if (e == GL_NO_ERROR) break;
    if (!errors.empty()) errors += ", ";
    errors += gl::errorName(e);
  }
  return errors;
}

}  // namespace fdphong
