// What fdphong-bench runs: views (scene, size, lights, shininess), one axis varied at a time
// around the base (1920x1080, 8 lights, shininess 64), and per view the methods (modes, peers,
// levels, adaptive targets, ablations). docs/benchmarks.md describes the sweep.
#pragma once

#include <fdphong/renderer.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fdphong::io {
struct Scene;
}

namespace fdphong::bench {

struct SceneSpec {
  std::string label;  ///< short name in the tables: sphere, spheres, torus, engine, dense
  std::string source;  ///< for io::loadScene: builtin:NAME or a file
};

struct View {
  std::string axis;  ///< which axis this view varies: scene (the base of each scene), size, lights, shininess
  int scene = 0;  ///< index into Plan::scenes
  int width = 1920, height = 1080;
  int lights = 8;
  float shininess = 64;  ///< <= 0: every material keeps its own
  std::string id(const std::vector<SceneSpec>& scenes) const;  ///< e.g. sphere-1920x1080-l8-s64 (smat: the mesh's own)
};

/// Library: fdphong's renderer. CpuRecursive: the paper's CPU subdivision (cpu_recursive.hpp).
/// LeanPhong, LeanGouraud: hand-written single-purpose shaders for the view's light set (lean_peer.hpp).
enum class Peer { Library, CpuRecursive, LeanPhong, LeanGouraud };

struct Method {
  Peer peer = Peer::Library;
  /// phong, gouraud, phong-lean, gouraud-lean, uniform, adaptive, conventional, ablation, cpu-recursive,
  /// budget
  std::string family;
  Config config;  ///< the library's configuration (CpuRecursive: only `level`; lean: only `mode`)
  std::string ablation =
      "none";  ///< ablation: the scheme switched off (dual_space, culling, htest, recovery, batching)
  /// Estimated generated triangles before any filtering (for the skip caps); <= 0 unknown.
  double estimatedTriangles = 0;
  /// batching off: the label of the run with batching on whose measured triangles this draw gets
  /// in one call (the skip cap for one huge draw applies to them).
  std::string singleDrawOf;
  /// The library run of the view whose image this run's is also compared with (lean peers: the
  /// same shading mode in fdphong, "phong" or "gouraud"); "" for none.
  std::string counterpart;
  /// budget family: the frame-time budget as a multiple of the view's fdphong Gouraud frame time;
  /// the run steers the adaptive error target with FrameBudget, then times the target it reached.
  double budgetFactor = 0;

  int level() const;  ///< 0 phong/gouraud, -1 adaptive, else the uniform level
  std::string pattern() const;  ///< native, lattice or none
  /// Whether its knob is an error target (adaptive subdivision, auto mode) rather than a level.
  bool targeted() const { return config.adaptive || config.mode == ShadingMode::Auto; }
  std::string label() const;  ///< unique within a view, e.g. "uniform native L8", "ablation htest L8"
};

struct PlanOptions {
  bool quick = false;
  std::string enginePath = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  std::vector<std::string> scenes;  ///< restrict to these labels (empty: all)
  std::vector<std::string> axes;  ///< restrict to these axes (empty: all)
  /// the scenes the size, lights and shininess axes run on (empty: spheres, the multi-object scene)
  std::vector<std::string> axisScenes;
  /// restrict to these families (empty: all); per-pixel Phong, every view's reference, always runs
  std::vector<std::string> families;
  /// The corpus instead of the sweep: meshes nobody tuned fdphong for (corpusGenerators() and the
  /// models under corpusModelDir), one view each at 1920x1080 with 8 lights and the mesh's own
  /// shininess, uniform levels against adaptive targets (docs/benchmarks.md, "The corpus").
  bool corpus = false;
  std::string corpusModelDir = "/usr/share/assimp/models";
};

/// The corpus's own generated meshes: builtin:NAME:SEED scenes (fdphong::io::corpusGeneratorNames).
std::vector<SceneSpec> corpusGenerators();
/// Every .obj, .gltf and .glb file under `dir`, sorted by path, labelled by file name (without
/// extension; a repeated name gets its folder's too). Which of them load is decided by the caller.
std::vector<SceneSpec> corpusModels(const std::string& dir);
/// The uniform levels and adaptive targets of a corpus view.
std::vector<int> corpusLevels();
std::vector<float> corpusTargets();

struct Plan {
  std::vector<SceneSpec> scenes;
  std::vector<View> views;
  std::vector<std::vector<Method>> methods;  ///< per view; the first is always per-pixel Phong
};

/// `baseTriangles[i]`: triangles of scene i (for the estimates).
Plan makePlan(const PlanOptions& options, const std::vector<std::size_t>& baseTriangles);
/// The scenes a plan with these options uses (load them, then call makePlan with their sizes).
std::vector<SceneSpec> planScenes(const PlanOptions& options);

/// The camera every run of `view` of `scene` draws with: fdphong-render's default orbit, framing it.
Camera viewCamera(const io::Scene& scene, const View& view);

/// Triangles GL's triangle domain makes at uniform level L (docs/field-notes: 3L^2/2 even,
/// (3L^2-1)/2 odd) and the lattice pattern's 2L^2 (half degenerate).
double nativeTriangles(int level);
double latticeTriangles(int level);

}  // namespace fdphong::bench
