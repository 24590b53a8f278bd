// The viewer's own GL (through libepoxy, never plain libGL symbols): puts the offscreen renders
// on the window (shaded, split Phong | current, error heatmap), overlays the wireframe, and reads
// the window back for screenshots. fdphong draws only into OffscreenTargets.
#pragma once

#include <fdphong/context.hpp>
#include <fdphong/image.hpp>
#include <fdphong/math.hpp>
#include <fdphong/shader_program.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace fdphong::viewer {

/// Heatmap colour ramp shared by the shader and the legend: stop i sits at i / (kHeatStops - 1).
constexpr int kHeatStops = 5;
const std::array<Vec3, kHeatStops>& heatStops();

struct CompositeParams {
  int width = 0, height = 0;  ///< framebuffer pixels (all textures have this size)
  std::uint32_t current = 0;  ///< colour texture of the current mode
  std::uint32_t reference = 0;  ///< colour texture of per-pixel Phong (split, heatmap)
  std::uint32_t wire = 0;  ///< wireframe colour texture (alpha = line coverage), 0 = none
  int view = 0;  ///< 0 shaded, 1 split, 2 heatmap
  float splitX = 0;  ///< split: framebuffer x of the divider
  float heatFullScale = 16;  ///< heatmap: error (1/255 units) shown as the last stop
  Vec3 wireColour{0.2f, 0.9f, 1.0f};
  float wireOpacity = 0.7f;
  Vec3 background{0.1f, 0.1f, 0.12f};
};

class Compositor {
 public:
  Compositor() = default;
  Compositor(const Compositor&) = delete;
  Compositor& operator=(const Compositor&) = delete;
  ~Compositor();

  /// Builds the composite program through fdphong's compile path; needs the window's context
  /// current. False + error on failure. Destroy the Compositor before `context`.
  bool init(const Context& context, std::string& error);
  /// Draws the composite into the window's framebuffer (0) over the whole viewport.
  void composite(const CompositeParams& p);
  /// Copies depth from one FBO to another of the same size, then binds `to` and clears its colour
  /// to (0, 0, 0, 0), keeping the copied depth: the wireframe pass tests against the shaded depth.
  void prepareWirePass(std::uint32_t from, std::uint32_t to, int width, int height);
  /// Polygon offset for lines (toward the viewer) on or off: the wireframe wins the depth test.
  void lineOffset(bool on);
  /// Binds the window's framebuffer, full viewport, clears it.
  void bindWindow(int width, int height, Vec3 background);
  /// Reads the window's back buffer (rows top to bottom).
  Image readWindow(int width, int height);
  /// The GL_RENDERER / GL_VERSION strings of the current context.
  static std::string glString(unsigned name);

 private:
  std::optional<ShaderProgram> program_;
  unsigned vao_ = 0;
  int uView_ = -1, uSplit_ = -1, uScale_ = -1, uWire_ = -1, uWireColour_ = -1, uBackground_ = -1, uStops_ = -1;
};

}  // namespace fdphong::viewer
