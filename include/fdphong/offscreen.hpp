// fdphong/offscreen.hpp: an offscreen render target (RGBA8 colour + 24-bit depth) and readback.
// For headless rendering and the viewer's comparison views; a host drawing into its own
// framebuffer needs none of this.
#pragma once

#include <fdphong/context.hpp>
#include <fdphong/image.hpp>
#include <fdphong/math.hpp>
#include <fdphong/result.hpp>

#include <cstdint>
#include <memory>

namespace fdphong {

class OffscreenTarget {
 public:
  static Result<OffscreenTarget> create(const Context& context, int width, int height);

  OffscreenTarget(OffscreenTarget&&) noexcept;
  OffscreenTarget& operator=(OffscreenTarget&&) noexcept;
  ~OffscreenTarget();

  int width() const;
  int height() const;
  std::uint32_t framebuffer() const;  ///< GL name of the FBO
  std::uint32_t colourTexture() const;  ///< GL name of the colour attachment (a texture)

  /// Binds the FBO for drawing and sets the viewport to cover it. Unlike Renderer::draw this
  /// deliberately leaves the binding and viewport changed: that is what it is for.
  void bind();
  /// bind(), then clears colour to (r, g, b, alpha) and depth to 1. fdphong's renders use alpha 0
  /// for the background so that coverage can be read back.
  void clear(Vec3 colour, float alpha = 0.0f);
  /// Reads the colour attachment, rows top to bottom. Restores the read binding it changes.
  Image read() const;

  struct Impl;

 private:
  explicit OffscreenTarget(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fdphong
