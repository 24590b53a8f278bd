// fdphong/headless.hpp: GL 4.x core contexts without a window, target fdphong::headless.
// Used by the tests, fdphong-render and fdphong-bench; hosts with their own context never need it.
//
// Backends: EGL surfaceless (EGL_MESA_platform_surfaceless, the default) and OSMesa (deprecated
// upstream and removed in Mesa 25.1, so optional). Both give Mesa's llvmpipe on a machine
// without a GPU; EGL gives the GPU driver where one exists.
#pragma once

#include <fdphong/context.hpp>
#include <fdphong/result.hpp>

#include <memory>
#include <string>
#include <vector>

namespace fdphong {

enum class HeadlessBackend { Egl, OsMesa };

const char* backendName(HeadlessBackend backend);  ///< "egl" / "osmesa"
/// Parses "egl" or "osmesa".
Result<HeadlessBackend> parseBackend(const std::string& name);
/// $FDPHONG_BACKEND when set (egl|osmesa), else EGL.
Result<HeadlessBackend> defaultBackend();
/// The backends compiled into this build.
std::vector<HeadlessBackend> availableBackends();

class HeadlessContext {
 public:
  /// Creates a core-profile context of at least `major.minor` and makes it current.
  static Result<HeadlessContext> create(HeadlessBackend backend, int major = 4, int minor = 5);

  HeadlessContext(HeadlessContext&&) noexcept;
  HeadlessContext& operator=(HeadlessContext&&) noexcept;
  ~HeadlessContext();

  HeadlessBackend backend() const;
  /// The loader to hand to fdphong::Context::create (eglGetProcAddress / OSMesaGetProcAddress).
  GetProcAddress getProcAddress() const;
  Status makeCurrent();

  struct Impl;

 private:
  explicit HeadlessContext(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fdphong
