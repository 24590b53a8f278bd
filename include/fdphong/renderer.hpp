// fdphong/renderer.hpp: the shading modes (the paper's subdivision and its rivals), drawn into whatever
// framebuffer the host has bound.
//
// GL state contract: draw() restores every piece of GL state it changes: program, VAO, array,
// element-array, uniform and atomic-counter buffer bindings (indexed ones included),
// GL_PATCH_VERTICES, polygon mode, depth test/func/mask, cull face enable, blend enable, active
// texture unit and the 2D texture bound on the unit fdphong uses. It never touches the
// framebuffer binding, viewport or clear state.
//
// Uniform block: every program declares `FdphongFrame` (std140, layout in shaders/README.md),
// bound at Config::uniformBinding. fdphong fills its own buffer there during draw().
#pragma once

#include <fdphong/context.hpp>
#include <fdphong/math.hpp>
#include <fdphong/mesh.hpp>
#include <fdphong/result.hpp>
#include <fdphong/scene_types.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fdphong {

enum class ShadingMode {
  Phong,  ///< lighting at every pixel: the reference
  Gouraud,  ///< lighting at every vertex of the base mesh
  Subdivision,  ///< the paper: forward-difference subdivision, lighting at every generated vertex
  /// The paper's reference [11]: a triangle that may hold a highlight (the H-test's bound) is shaded
  /// per pixel, every other one per vertex. Decided per cluster for fdphong's own meshes with the
  /// cluster tier (Config::clusters), else per triangle in a geometry stage. Colours can step along
  /// an edge between the two kinds.
  Mixed,
  /// The paper's references [8][9]: lighting at each triangle's corners and edge midpoints,
  /// interpolated quadratically per pixel (continuous across shared edges).
  Quadratic,
  /// The cheapest way to keep the frame within Config::errorTarget (RMSE), per cluster and per
  /// draw (fdphong's own meshes with the cluster tier): culled; Gouraud, per-pixel Phong or adaptive
  /// subdivision, from each cluster's Gouraud error against per-pixel lighting estimated on the CPU
  /// and the cost model (Config::costs): no cluster over the target on its own, the draw within 0.7x
  /// it, the cheapest upgrades per error removed (src/shading/auto_mode.hpp). Host VAOs and
  /// capture() draw adaptive subdivision at 0.6x the target.
  Auto,
};

/// What auto mode's choice between per-pixel Phong and adaptive subdivision weighs, per cluster:
/// the cost of each on the running context in microseconds per unit. scripts/calibrate-costs
/// measures them on the machine it runs on, each path alone; the defaults are llvmpipe's (Mesa
/// 22.3, 2 cores), the patch costs raised to what frames that mix the paths measured there
/// (docs/benchmarks.md, "Auto's cost model"). A host on a GPU sets its own.
struct CostModel {
  double patchUs = 8;  ///< a triangle through the (adaptive) patch path, its control stage sampling the lights
  double generatedTriangleUs = 0.5;  ///< each further generated triangle
  double pixelLightUs = 0.006;  ///< per-pixel lighting, per covered pixel and light
  double patchDrawUs = 3000;  ///< drawing by the patch path at all, once a draw
};

/// Which generated pattern the subdivision uses (docs/paper-mapping.md compares them).
enum class TessellationPattern {
  Native,  ///< GL's triangle domain: concentric rings, per-edge levels possible
  Lattice,  ///< quad domain folded onto the triangle: the paper's L*L lattice, one level for all edges
};

enum class ReflectionModel { Phong, BlinnPhong };

struct Config {
  ShadingMode mode = ShadingMode::Subdivision;
  ReflectionModel reflection = ReflectionModel::Phong;
  bool srgbOutput = false;  ///< false: linear RGB written as is; true: sRGB-encoded in the shader
  /// Programs specialised for what a draw fixes: the light count and each light's type and
  /// attenuation, the reflection model, two-sidedness, texture, sRGB output are compiled in (one
  /// program per shape of the light set, built on first use and kept; moving or recolouring lights
  /// compiles nothing). false: one general program for any lights, deciding all of it per pixel
  /// or vertex, as a host using shaders/ without these #defines gets (same images within rounding).
  bool specialise = true;

  // Subdivision: the paper's schemes, each a switch so it can be measured alone.
  int level = 4;  ///< uniform level, 1 .. GL_MAX_TESS_GEN_LEVEL
  TessellationPattern pattern = TessellationPattern::Native;
  bool dualSpace = true;  ///< §III.A: project corners once; off: project every generated vertex
  bool recovery = true;  ///< §II: shared edges from their endpoints, bit-identical; off: naive
  bool conventional = false;  ///< in-GPU baseline: barycentric object space, full transforms per
      ///< vertex, no forward differences and no filtering
  // Triangle filtering (§III.B), per patch in the control stage.
  bool cullBackFaces = true;  ///< pre-culling (ignored for two-sided materials)
  bool clip = true;  ///< pre-clipping: drop patches outside one clip plane
  bool hTest = true;  ///< H-test: a patch no light can give a specular term above
      ///< hTestThreshold is drawn whole (level 1, plain Gouraud). Native
      ///< pattern only: the lattice needs one level everywhere
  float hTestThreshold = 1.0f / 255.0f;  ///< specular term (0..1) below which a highlight is invisible
  bool adaptive = false;  ///< per-edge levels from screen size and specular need, not `level`
  float errorTarget = 2.0f;  ///< adaptive and auto: tolerated colour error, in 1/255 units
  CostModel costs;  ///< auto: what per-pixel Phong and subdivision cost here
  float pixelsPerEdge = 1.0f;  ///< adaptive: a generated edge need not be shorter than this (pixels);
      ///< larger values trade the error target for speed
  int maxLevel = 64;  ///< adaptive: cap on any edge's level (also capped by GL_MAX_TESS_GEN_LEVEL)

  // Draw path.
  bool wireframe = false;  ///< draw the generated triangles as lines (polygon mode restored after)
  /// A view of how each triangle was drawn, for debugging and the viewer: every program mixes its
  /// colour 45% towards its path's tint (Gouraud green, per-pixel Phong blue, subdivision red,
  /// mixed purple, quadratic yellow), so auto mode's and the cluster tier's choices show per
  /// cluster. Off, the programs are exactly the untinted ones.
  bool tintByPath = false;
  /// Light every pixel of the triangles the frame draws, as Phong mode lights the base mesh's,
  /// instead of every vertex: every mode (subdivision uniform, adaptive, lattice and conventional,
  /// auto, Gouraud, mixed, quadratic) draws the very triangles, coverage and depth it draws
  /// without it, with per-pixel Phong's colours. The reference that tells a frame's shading error
  /// from where its edges fall (fdphong-render --compare-to phong, max_shading_error). capture()
  /// ignores it.
  bool lightPerPixel = false;
  int batchTriangleBudget = 0;  ///< generated triangles per draw range (Stats::drawRanges); 0 = chosen from the renderer
  /// The cluster tier (subdivision, fdphong's own meshes): per draw, on the CPU, each cluster of
  /// ~124 triangles is culled, drawn by the Gouraud vertex path when no edge of it can need more
  /// than level 1 ("plain"), or sent to the tessellation path. Shared edges stay watertight (the
  /// control stage keeps plain clusters' edges at level 1). Host VAOs and capture() have no clusters.
  bool clusters = true;
  bool collectStats = true;  ///< pipeline-statistics queries and per-patch counters

  AttributeLocations locations;
  std::uint32_t uniformBinding = 0;  ///< uniform buffer binding point of FdphongFrame
  std::uint32_t atomicCounterBinding = 0;  ///< atomic counter buffer binding of the patch counters
  std::uint32_t textureUnit = 0;  ///< unit of the base-colour texture

  // Shaders: a directory searched before the embedded copies (hot reload); empty = embedded only.
  std::string shaderDirectory;
  /// Extra #defines for every program (tests: "FDPHONG_PARITY_OFFSET 3", "FDPHONG_MARK_NONFINITE").
  std::vector<std::string> extraDefines;

  /// Checks ranges; the error names the field, its value and the allowed range.
  Status validate(const ContextInfo& info) const;
};

/// What the last draw() did.
struct Stats {
  std::uint64_t patches = 0;  ///< triangles submitted
  std::uint64_t patchesCulledBackFace = 0;
  std::uint64_t patchesCulledFrustum = 0;
  std::uint64_t patchesWhole = 0;  ///< left at level 1 (H-test or adaptive level 1)
  std::uint64_t patchesSubdivided = 0;
  std::uint64_t primitivesGenerated = 0;  ///< GL_PRIMITIVES_GENERATED
  std::uint64_t evaluationInvocations = 0;  ///< GL_TESS_EVALUATION_SHADER_INVOCATIONS (0 without the query)
  std::uint64_t drawCalls = 0;  ///< GL draw calls (a glMultiDrawElements is one)
  /// Index ranges drawn, after batching: the sub-draws of the multi-draw calls, which a driver may
  /// run one by one (Mesa's software renderers do: each is a run of the evaluation stage).
  std::uint64_t drawRanges = 0;
  /// The cluster tier (Config::clusters): clusters culled on the CPU, drawn by the plain (Gouraud)
  /// path, and sent to the patch path; `patches` counts only the triangles of the last.
  std::uint64_t clustersCulled = 0, clustersPlain = 0, clustersPatch = 0;
  /// Auto mode: of the clusters drawn, those shaded by Gouraud, per-pixel Phong and adaptive
  /// subdivision (clustersPlain = clustersGouraud + clustersPhong, clustersPatch = clustersSubdiv).
  std::uint64_t clustersGouraud = 0, clustersPhong = 0, clustersSubdiv = 0;
  /// Mixed mode: the triangles shaded per pixel and per vertex - whole clusters' with the cluster
  /// tier (clustersPatch / clustersPlain), else what its geometry stage decided per triangle (0
  /// without atomic counters); triangles culled in the geometry stage count in neither.
  std::uint64_t trianglesPerPixel = 0, trianglesPerVertex = 0;
  bool patchCountsMeasured = false;  ///< false: patch kinds unknown (no atomic counters)
  bool invocationsMeasured = false;  ///< false: no ARB_pipeline_statistics_query
  double gpuMilliseconds = -1;  ///< GL_TIME_ELAPSED; -1 when not measured
  /// Programs compiled and linked since the previous draw (by this draw, or by setLights,
  /// setMaterial or setConfig before it: a light set or material of a new shape), and their
  /// wall time in milliseconds. 0 while every variant the scene needs is cached.
  std::uint64_t programsBuilt = 0;
  double programBuildMilliseconds = 0;

  /// Adds another draw's counters (a frame of several objects): counts add up, GPU times add
  /// while both are measured, the "measured" flags are those of the last draw.
  Stats& operator+=(const Stats& other);
};

/// What the draws of one frame did (Renderer::beginFrame, Renderer::frameStats).
struct FrameStats {
  std::uint64_t frame = 0;  ///< beginFrame() calls before its draws (0: the draws before the first)
  std::uint64_t draws = 0;  ///< draw() and drawVertexArray() calls that drew something
  /// Draws whose GPU results were lost (more draws in flight than the renderer keeps slots for:
  /// 4096 from the first beginFrame() on, 64 before it): `total` has only what the CPU knew of them.
  std::uint64_t drawsUnmeasured = 0;
  /// Every draw's Stats added up (Stats::operator+=); gpuMilliseconds is their sum while all
  /// measured it.
  Stats total;
  bool complete = false;  ///< false until some frame's results have all arrived
};

class Renderer {
 public:
  /// Creates a renderer; programs are compiled on first use of each configuration (or now for
  /// the given config, so compile errors surface here).
  static Result<Renderer> create(const Context& context, const Config& config = {});

  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  ~Renderer();

  /// Validates and applies a new configuration; compiles what it needs.
  Status setConfig(const Config& config);
  const Config& config() const;
  /// Drops every compiled program and rebuilds the current one from the sources (with
  /// Config::shaderDirectory set, edits on disk take effect: hot reload). On error the old
  /// programs are gone and draw() reports the error until a reload succeeds.
  Status reloadShaders();

  /// Up to kMaxLights lights; more is an error.
  Status setLights(const std::vector<Light>& lights);
  /// Shininess must be in 1..1024 and colours finite.
  Status setMaterial(const Material& material);
  void setCamera(const Camera& camera);

  /// Draws an fdphong Mesh with the given model matrix.
  Status draw(const Mesh& mesh, const Mat4& model = Mat4::identity());
  /// Draws a host-owned VAO: `indexCount` indices of GL_UNSIGNED_INT (indexType 4), GL_UNSIGNED_SHORT
  /// (2) or GL_UNSIGNED_BYTE (1) from its element buffer, as a triangle list, attributes at
  /// Config::locations. `indexCount` must be a multiple of 3.
  Status drawVertexArray(std::uint32_t vertexArray, std::uint32_t indexCount, int indexSize = 4,
                         const Mat4& model = Mat4::identity());

  /// Programs compiled and kept (each configuration, material kind and light-set shape drawn so
  /// far is one; at most 64, the least recently used dropped first).
  std::size_t programCount() const;

  /// Counters of the last draw. The query results are read here (or before the next draw), so
  /// this call waits for the GPU to finish that draw; a host that never calls it never waits.
  /// Needs the GL context current, like every other call.
  const Stats& stats() const;

  /// Starts the next frame: call it once per frame before its draws. It asks the GPU nothing.
  /// In auto mode the error target is then the frame's: the draws share it (from the frame before,
  /// the upgrades worth making across all of them); without frames each draw meets it alone.
  void beginFrame();
  /// The latest frame whose draws' results have all arrived, normally the one before the frame
  /// just begun (after a glFinish, that one). It asks the GPU, never waiting, which earlier draws'
  /// results are in: ask after the previous frame was flushed (a swap or glFinish) and before the
  /// next one's draws, or on some drivers (llvmpipe) the question itself flushes the scene. A host
  /// that draws many objects a frame reads its statistics here instead of stats() after each
  /// object, which waits for every draw in turn. stats() still works, and its reads count in the
  /// frame.
  const FrameStats& frameStats() const;

  /// One generated vertex as the evaluation stage emitted it (transform feedback).
  struct CapturedVertex {
    Vec4 clip;  ///< gl_Position
    Vec3 eye;  ///< eye-space position the vertex was lit at
    Vec3 diffuse;  ///< lit colour, before the base-colour texture (linear)
    Vec3 specular;
    float outerLevels[3];  ///< the patch's gl_TessLevelOuter[0..2] (edges 1-2, 2-0, 0-1) as the tessellator used them
    float innerLevel;  ///< gl_TessLevelInner[0]
    std::int32_t corners[3];  ///< the patch's corner vertex indices (as in the element buffer)
  };
  /// Subdivision mode only: runs the current configuration with rasterisation discarded and
  /// returns every generated triangle's vertices (three per triangle, in emission order). For
  /// verification (tests, fdphong-ref); it costs a query round trip and a readback. Like draw(), it
  /// needs a complete draw framebuffer bound (of any size), though nothing is drawn into it.
  Result<std::vector<CapturedVertex>> capture(const Mesh& mesh, const Mat4& model = Mat4::identity());

  struct Impl;

 private:
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

const char* modeName(ShadingMode mode);  ///< "phong", "gouraud", "subdiv", "mixed", "quadratic", "auto"
const char* patternName(TessellationPattern p);  ///< "native", "lattice"
/// The inverses of modeName and patternName; the error names the value and the choices.
Result<ShadingMode> parseMode(const std::string& name);
Result<TessellationPattern> parsePattern(const std::string& name);
/// The highest tessellation level of a context: GL_MAX_TESS_GEN_LEVEL, or GL 4.0's guaranteed
/// minimum (64) for a ContextInfo not read from a context (a front-end checking flags early).
int maxTessellationLevel(const ContextInfo& info);

}  // namespace fdphong
