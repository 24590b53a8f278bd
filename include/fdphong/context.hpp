// fdphong/context.hpp: fdphong's view of a GL context the host owns.
//
// fdphong never creates, makes current or destroys a context, and imposes no GL loader: it loads
// a private table of GL entry points through the getProcAddress the host passes
// (eglGetProcAddress, OSMesaGetProcAddress and glfwGetProcAddress all fit as they are).
//
// Threading: a Context and everything created from it (Renderer, Mesh, OffscreenTarget) must be
// used on the thread where the host's GL context is current, and must not outlive that context.
// Destroy fdphong objects before the Context, and the Context before the GL context.
#pragma once

#include <fdphong/result.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace fdphong {

/// What every GL loader returns for an entry point.
using ProcAddress = void (*)();
/// The host's function lookup: name -> entry point (nullptr when missing).
using GetProcAddress = std::function<ProcAddress(const char* name)>;

enum class LogLevel { Debug, Info, Warning, Error };
/// Called for every message fdphong has: errors (also returned as Result), warnings (a shader
/// that compiled with a log), and GL debug output when enabled. fdphong never prints.
using LogCallback = std::function<void(LogLevel level, std::string_view message)>;

/// What the context can do, read once at creation.
struct ContextInfo {
  std::string renderer;  ///< GL_RENDERER
  std::string vendor;  ///< GL_VENDOR
  std::string version;  ///< GL_VERSION
  int majorVersion = 0;
  int minorVersion = 0;
  int maxTessGenLevel = 0;  ///< GL_MAX_TESS_GEN_LEVEL (at least 64 on any GL 4.0 implementation)
  int maxPatchVertices = 0;
  int maxUniformBufferBindings = 0;
  int maxAtomicCounterBufferBindings = 0;
  int maxCombinedTextureImageUnits = 0;
  int maxVertexAttribs = 0;
  bool pipelineStatistics = false;  ///< ARB_pipeline_statistics_query (or GL 4.6)
  bool atomicCounters = false;  ///< GL 4.2 or ARB_shader_atomic_counters: per-patch filter stats
  bool debugOutput = false;  ///< KHR_debug (or GL 4.3)
  bool softwareRenderer = false;  ///< llvmpipe / softpipe: used to pick the default batch budget
  /// Most vertices the tessellator may generate in one run of the evaluation stage before the
  /// driver misdraws; 0 = no known limit. Mesa's draw module (llvmpipe, softpipe) keeps a run's
  /// output in 16-bit indices: 65536. The renderer sizes its patch draws to stay under it.
  std::uint32_t maxTessellatedVerticesPerRun = 0;
};

struct ContextOptions {
  LogCallback log;  ///< may be empty
  bool debugOutput = false;  ///< route KHR_debug messages to `log` (needs a debug context for all)
  /// Overrides ContextInfo::maxTessellatedVerticesPerRun: -1 = detect from the renderer, 0 = assume
  /// no limit (tests use it to show the driver defect the limit avoids), N = at most N.
  std::int64_t tessellatedVerticesPerRun = -1;
};

class Context {
 public:
  /// Loads fdphong's GL table from the current context. Fails (naming renderer and version) when
  /// the context is older than GL 4.0 or lacks tessellation shaders, or when an entry point is missing.
  static Result<Context> create(const GetProcAddress& getProcAddress, ContextOptions options = {});

  Context(Context&&) noexcept;
  Context& operator=(Context&&) noexcept;
  ~Context();

  const ContextInfo& info() const;
  /// Sends a message to the log callback (used by every fdphong object of this context).
  void log(LogLevel level, std::string_view message) const;
  /// GL errors raised since the last call (glGetError drained), as text; empty when none.
  std::string drainErrors() const;
  /// Number of KHR_debug messages of type error seen since creation (0 when debug output is off).
  int debugErrorCount() const;
  /// glFinish(): blocks until the GL has completed every command (for wall-clock timing).
  void finish() const;

  struct Impl;
  Impl& impl() const { return *impl_; }

 private:
  explicit Context(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fdphong
