#include <fdphong/offscreen.hpp>

#include "gl/context_impl.hpp"
#include "gl/handle.hpp"
#include "gl/state_guard.hpp"

#include <cstring>
#include <string>

namespace fdphong {

struct OffscreenTarget::Impl {
  const Context::Impl* context = nullptr;
  int width = 0, height = 0;
  gl::Framebuffer framebuffer;
  gl::Texture colour;
  gl::Renderbuffer depth;
};

OffscreenTarget::OffscreenTarget(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OffscreenTarget::OffscreenTarget(OffscreenTarget&&) noexcept = default;
OffscreenTarget& OffscreenTarget::operator=(OffscreenTarget&&) noexcept = default;
OffscreenTarget::~OffscreenTarget() = default;
int OffscreenTarget::width() const { return impl_->width; }
int OffscreenTarget::height() const { return impl_->height; }
std::uint32_t OffscreenTarget::framebuffer() const { return impl_->framebuffer.id(); }
std::uint32_t OffscreenTarget::colourTexture() const { return impl_->colour.id(); }

Result<OffscreenTarget> OffscreenTarget::create(const Context& context, int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    return Error{"offscreen target size " + std::to_string(width) + "x" + std::to_string(height) +
                 " is out of range (1..16384)"};
  const gl::Functions& gl = context.impl().gl;
  auto impl = std::make_unique<Impl>();
  impl->context = &context.impl();
  impl->width = width;
  impl->height = height;
  gl::ErrorScope errors(context.impl(), "offscreen target creation");
  GLenum status = 0;
  {
    auto keptFramebuffer = gl::keepFramebuffer(gl, GL_DRAW_FRAMEBUFFER);
    auto keptTexture = gl::keepTexture2D(gl);
    auto keptRenderbuffer = gl::keepRenderbuffer(gl);
    impl->colour = gl::Texture::create(gl);
    gl.BindTexture(GL_TEXTURE_2D, impl->colour.id());
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    impl->depth = gl::Renderbuffer::create(gl);
    gl.BindRenderbuffer(GL_RENDERBUFFER, impl->depth.id());
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    impl->framebuffer = gl::Framebuffer::create(gl);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, impl->framebuffer.id());
    gl.FramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, impl->colour.id(), 0);
    gl.FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, impl->depth.id());
    status = gl.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
  }
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return Error{"offscreen framebuffer incomplete (status 0x" + std::to_string(status) + ")"};
  if (std::string raised = errors.raised(); !raised.empty())
    return Error{"offscreen target creation failed: " + raised};
  return OffscreenTarget(std::move(impl));
}

void OffscreenTarget::bind() {
  const gl::Functions& gl = impl_->context->gl;
  gl.BindFramebuffer(GL_FRAMEBUFFER, impl_->framebuffer.id());
  gl.Viewport(0, 0, impl_->width, impl_->height);
}

void OffscreenTarget::clear(Vec3 colour, float alpha) {
  const gl::Functions& gl = impl_->context->gl;
  bind();
  gl.ClearColor(colour.x, colour.y, colour.z, alpha);
  gl.ClearDepth(1.0);
  gl::ScopedDepthMask keptMask(gl);
  gl.DepthMask(GL_TRUE);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

Image OffscreenTarget::read() const {
  const gl::Functions& gl = impl_->context->gl;
  Image upsideDown(impl_->width, impl_->height);
  {
    auto keptRead = gl::keepFramebuffer(gl, GL_READ_FRAMEBUFFER);
    auto keptAlignment = gl::keepPixelStore(gl, GL_PACK_ALIGNMENT);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, impl_->framebuffer.id());
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, impl_->width, impl_->height, GL_RGBA, GL_UNSIGNED_BYTE, upsideDown.pixels.data());
  }
  Image image(impl_->width, impl_->height);
  const std::size_t row = std::size_t(impl_->width) * 4;
  for (int y = 0; y < impl_->height; ++y) std::memcpy(image.at(0, y), upsideDown.at(0, impl_->height - 1 - y), row);
  return image;
}

}  // namespace fdphong
