// The conventional peer of the paper: recursive subdivision on the CPU (Fig. 1: an explicit stack
// of triangles, each pop generating its edge points and pushing its children), every generated
// vertex projected and lit on the CPU (the same lighting.glsl, see cpu_lighting.hpp), the whole
// mesh uploaded every frame and drawn by a minimal pass-through program. It draws with its own GL
// loader, libepoxy, on the context fdphong runs in (EGL only: epoxy does not know OSMesa).
#pragma once

#include "cpu_lighting.hpp"

#include <fdphong/io.hpp>
#include <fdphong/renderer.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace fdphong::bench {

/// A vertex of the recursion's output: what the pass-through program reads.
struct CpuVertex {
  float clip[4];
  float diffuse[3];
  float specular[3];
};

/// The recursive scheme itself, without GL: level L splits by the prime factors of L, smallest
/// first (for powers of two exactly the paper's halving; fdphong::reference does the same).
class RecursiveSubdivider {
 public:
  explicit RecursiveSubdivider(int level);
  int level() const { return level_; }

  struct InputVertex {
    float eye[3];
    float normal[3];
  };
  /// Subdivides one eye-space triangle; appends generated vertices (lit and projected) to
  /// `vertices` and L*L triangles to `indices`. Returns the number of vertices generated.
  std::size_t run(const InputVertex& a, const InputVertex& b, const InputVertex& c, const CpuLighting& lighting,
                  const Mat4& projection, std::vector<CpuVertex>& vertices, std::vector<std::uint32_t>& indices);

 private:
  struct Node {
    std::uint32_t v[3];
    int depth;
  };
  int level_;
  std::vector<int> factors_;
  std::vector<Node> stack_;
  std::vector<InputVertex> scratch_;  ///< eye position + normal of every generated vertex, by output index
};

/// Checks RecursiveSubdivider against fdphong::reference::RecursiveSubdivision (same lattice
/// points, same number of triangles) on one triangle; returns an empty string when they agree.
std::string checkAgainstReference(int level);

struct CpuFrameTimes {
  double generateMs = 0;  ///< subdivision + projection + lighting on the CPU
  double submitMs = 0;  ///< buffer upload and draw call (before the frame's glFinish)
};

class CpuRecursivePeer {
 public:
  /// Needs the GL context current. Compiles the pass-through program (through epoxy).
  static Result<std::unique_ptr<CpuRecursivePeer>> create();
  ~CpuRecursivePeer();

  /// Subdivides, lights, uploads and draws the whole scene into the bound framebuffer.
  /// `stats`: patches = base triangles, primitivesGenerated = triangles drawn, gpuMilliseconds from
  /// a GL_TIME_ELAPSED query around upload and draw.
  Status draw(const io::Scene& scene, const Camera& camera, const std::vector<Light>& lights, float shininessOverride,
              int level, Stats& stats, CpuFrameTimes& times);

 private:
  CpuRecursivePeer() = default;
  std::uint32_t program_ = 0, vao_ = 0, vertexBuffer_ = 0, indexBuffer_ = 0, timeQuery_ = 0;
  std::vector<CpuVertex> vertices_;
  std::vector<std::uint32_t> indices_;
  std::unique_ptr<RecursiveSubdivider> subdivider_;
  CpuLighting lighting_;
};

}  // namespace fdphong::bench
