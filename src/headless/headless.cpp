#include <fdphong/headless.hpp>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#if FDPHONG_HAVE_OSMESA
#include <GL/osmesa.h>
#endif

#include <cstdlib>
#include <cstring>

namespace fdphong {

struct HeadlessContext::Impl {
  HeadlessBackend backend = HeadlessBackend::Egl;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext eglContext = EGL_NO_CONTEXT;
#if FDPHONG_HAVE_OSMESA
  OSMesaContext osmesa = nullptr;
  unsigned char pixel[4] = {};  // OSMesa needs a colour buffer to make current; we draw into FBOs
#endif

  ~Impl() {
    if (eglContext != EGL_NO_CONTEXT) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display, eglContext);
    }
    if (display != EGL_NO_DISPLAY) eglTerminate(display);
#if FDPHONG_HAVE_OSMESA
    if (osmesa) OSMesaDestroyContext(osmesa);
#endif
  }
};

namespace {

std::string eglErrorText(EGLint e) {
  switch (e) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(e);
  }
}

Result<std::unique_ptr<HeadlessContext::Impl>> createEgl(int major, int minor) {
  auto impl = std::make_unique<HeadlessContext::Impl>();
  impl->backend = HeadlessBackend::Egl;
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (clientExtensions && std::strstr(clientExtensions, "EGL_MESA_platform_surfaceless") && getPlatformDisplay)
    impl->display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  else
    impl->display = eglGetDisplay(EGL_DEFAULT_DISPLAY);  // e.g. NVIDIA's EGL without the Mesa extension
  if (impl->display == EGL_NO_DISPLAY) return Error{"EGL: no display (is libegl-mesa0 installed?)"};
  EGLint eglMajor = 0, eglMinor = 0;
  if (!eglInitialize(impl->display, &eglMajor, &eglMinor)) {
    impl->display = EGL_NO_DISPLAY;
    return Error{"EGL: eglInitialize failed: " + eglErrorText(eglGetError())};
  }
  if (!eglBindAPI(EGL_OPENGL_API))
    return Error{"EGL: desktop OpenGL API not available: " + eglErrorText(eglGetError())};
  const char* displayExtensions = eglQueryString(impl->display, EGL_EXTENSIONS);
  bool noConfig = displayExtensions && std::strstr(displayExtensions, "EGL_KHR_no_config_context");
  EGLConfig config = nullptr;
  if (!noConfig) {
    const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLint found = 0;
    if (!eglChooseConfig(impl->display, want, &config, 1, &found) || found < 1)
      return Error{"EGL: no config for desktop OpenGL"};
  }
  const EGLint attributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,           major,   EGL_CONTEXT_MINOR_VERSION, minor, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  impl->eglContext = eglCreateContext(impl->display, noConfig ? EGL_NO_CONFIG_KHR : config, EGL_NO_CONTEXT, attributes);
  if (impl->eglContext == EGL_NO_CONTEXT)
    return Error{"EGL: cannot create an OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                 " core context: " + eglErrorText(eglGetError()) + " (fdphong needs GL 4.0 with tessellation)"};
  if (!eglMakeCurrent(impl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl->eglContext))
    return Error{"EGL: eglMakeCurrent without a surface failed: " + eglErrorText(eglGetError())};
  return impl;
}

#if FDPHONG_HAVE_OSMESA
Result<std::unique_ptr<HeadlessContext::Impl>> createOsMesa(int major, int minor) {
  auto impl = std::make_unique<HeadlessContext::Impl>();
  impl->backend = HeadlessBackend::OsMesa;
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            major,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            minor,
                            0};
  impl->osmesa = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!impl->osmesa)
    return Error{"OSMesa: cannot create an OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                 " core context (fdphong needs GL 4.0 with tessellation)"};
  if (!OSMesaMakeCurrent(impl->osmesa, impl->pixel, GL_UNSIGNED_BYTE, 1, 1))
    return Error{"OSMesa: OSMesaMakeCurrent failed"};
  return impl;
}
#endif

}  // namespace

const char* backendName(HeadlessBackend backend) { return backend == HeadlessBackend::Egl ? "egl" : "osmesa"; }

Result<HeadlessBackend> parseBackend(const std::string& name) {
  if (name == "egl") return HeadlessBackend::Egl;
  if (name == "osmesa") {
#if FDPHONG_HAVE_OSMESA
    return HeadlessBackend::OsMesa;
#else
    return Error{"backend \"osmesa\" was not built (configure with FDPHONG_WITH_OSMESA=ON)"};
#endif
  }
  return Error{"unknown backend \"" + name + "\" (expected egl or osmesa)"};
}

Result<HeadlessBackend> defaultBackend() {
  const char* env = std::getenv("FDPHONG_BACKEND");
  if (!env || !*env) return HeadlessBackend::Egl;
  Result<HeadlessBackend> parsed = parseBackend(env);
  if (!parsed) return Error{"FDPHONG_BACKEND: " + parsed.error()};
  return parsed;
}

std::vector<HeadlessBackend> availableBackends() {
#if FDPHONG_HAVE_OSMESA
  return {HeadlessBackend::Egl, HeadlessBackend::OsMesa};
#else
  return {HeadlessBackend::Egl};
#endif
}

HeadlessContext::HeadlessContext(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HeadlessContext::HeadlessContext(HeadlessContext&&) noexcept = default;
HeadlessContext& HeadlessContext::operator=(HeadlessContext&&) noexcept = default;
HeadlessContext::~HeadlessContext() = default;

Result<HeadlessContext> HeadlessContext::create(HeadlessBackend backend, int major, int minor) {
  if (backend == HeadlessBackend::Egl) {
    auto impl = createEgl(major, minor);
    if (!impl) return Error{impl.error()};
    return HeadlessContext(std::move(impl).value());
  }
#if FDPHONG_HAVE_OSMESA
  auto impl = createOsMesa(major, minor);
  if (!impl) return Error{impl.error()};
  return HeadlessContext(std::move(impl).value());
#else
  return Error{"backend \"osmesa\" was not built"};
#endif
}

HeadlessBackend HeadlessContext::backend() const { return impl_->backend; }

GetProcAddress HeadlessContext::getProcAddress() const {
#if FDPHONG_HAVE_OSMESA
  if (impl_->backend == HeadlessBackend::OsMesa)
    return [](const char* name) { return reinterpret_cast<ProcAddress>(OSMesaGetProcAddress(name)); };
#endif
  return [](const char* name) { return reinterpret_cast<ProcAddress>(eglGetProcAddress(name)); };
}

Status HeadlessContext::makeCurrent() {
#if FDPHONG_HAVE_OSMESA
  if (impl_->backend == HeadlessBackend::OsMesa)
    return OSMesaMakeCurrent(impl_->osmesa, impl_->pixel, GL_UNSIGNED_BYTE, 1, 1)
               ? Status::success()
               : Status(Error{"OSMesaMakeCurrent failed"});
#endif
  return eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->eglContext)
             ? Status::success()
             : Status(Error{"eglMakeCurrent failed: " + eglErrorText(eglGetError())});
}

}  // namespace fdphong
