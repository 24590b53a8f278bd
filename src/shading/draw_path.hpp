// The pipeline a configuration draws with. Config::mode names five of them; the conventional
// tessellation baseline (Config::conventional, a subdivision flag in the public API, kept as it is)
// is a sixth with stages, culling and statistics of its own, so every decision that depends on
// "which pipeline" asks pathOf() once instead of combining the mode with that flag.
#pragma once

#include <fdphong/renderer.hpp>

namespace fdphong::shading {

enum class DrawPath {
  Phong,  ///< phong.vert + phong.frag
  Gouraud,  ///< gouraud.vert + colour.frag
  Mixed,  ///< mixed mode's two passes (per-vertex, per-pixel) with their geometry stage
  Quadratic,  ///< quadratic.vert/.geom/.frag
  Subdivision,  ///< the paper's control and evaluation stages (uniform or adaptive levels)
  Conventional,  ///< the conventional tessellation shader: no forward differences, no filtering
};

/// Auto mode is drawn as adaptive subdivision (drawingConfig(), renderer_impl.hpp) and never asked.
constexpr DrawPath pathOf(const Config& config) {
  switch (config.mode) {
    case ShadingMode::Phong: return DrawPath::Phong;
    case ShadingMode::Gouraud: return DrawPath::Gouraud;
    case ShadingMode::Mixed: return DrawPath::Mixed;
    case ShadingMode::Quadratic: return DrawPath::Quadratic;
    case ShadingMode::Subdivision:
    case ShadingMode::Auto: break;
  }
  return config.conventional ? DrawPath::Conventional : DrawPath::Subdivision;
}

/// The path draws patches through tessellation stages (the paper's or the conventional ones).
constexpr bool tessellates(DrawPath path) { return path == DrawPath::Subdivision || path == DrawPath::Conventional; }

/// The rasteriser culls back faces for this path (every path but the paper's subdivision, whose
/// control stage culls per patch and keeps every generated triangle of a kept patch: a rasteriser
/// test there drops generated triangles that rounding flips, a crack pixel at lattice level 25 on
/// the watertight test's torus).
constexpr bool rasteriserCulls(DrawPath path) { return path != DrawPath::Subdivision; }

}  // namespace fdphong::shading
