// What one draw will issue, decided on the CPU before any GL call: the frame block, the programs
// in order with the index ranges each draws, what to measure and the counts already known. The
// planners (renderer.cpp for a whole index buffer, cluster_draw.cpp for the cluster tier) build it;
// Renderer::Impl::execute (draw_execute.cpp) is the one skeleton that issues it.
#pragma once

#include "gl/functions.hpp"
#include "shading/frame_block.hpp"
#include "shading/statistics_queries.hpp"

#include <fdphong/renderer.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace fdphong::shading {

/// (first triangle, triangles) of the bound element buffer.
using TriangleRange = std::pair<std::uint32_t, std::uint32_t>;

struct DrawStep {
  GLuint program = 0;
  /// GL_PATCHES (the ranges are the batch sizer's) or triangles; either way all ranges in one draw
  /// call (glMultiDrawElements where there are several).
  bool patches = false;
  bool rasteriserCulls = false;  ///< GL_CULL_FACE for this step
  std::vector<TriangleRange> ranges;
};

struct DrawPlan {
  GLuint vertexArray = 0;
  int indexSize = 4;
  FrameBlock frame{};
  std::vector<DrawStep> steps;  ///< in order; empty: nothing to draw (no programs were asked for)
  Measurements measure;
  Stats stats;  ///< what the CPU knows before the draw (patches, clusters)
  bool capture = false;  ///< transform feedback around the steps (Renderer::capture)
  /// Per-vertex flags to upload into `flagBuffer` first (the cluster tier's plain flags), or null.
  GLuint flagBuffer = 0;
  const std::vector<std::uint8_t>* flags = nullptr;
  const char* what = "";  ///< names the draw in its GL error ("subdiv, clusters")
};

}  // namespace fdphong::shading
