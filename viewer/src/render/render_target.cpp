#include "render/render_target.h"

#include <stdexcept>
#include <string>

#include "gl/gl_functions.h"
#include "gl/gl_info.h"

namespace c2g2::viewer {

namespace {

void check_size(int width, int height) {
  if (width < 1 || height < 1 || width > RenderTarget::kMaxSide || height > RenderTarget::kMaxSide) {
    throw std::runtime_error("render target size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(RenderTarget::kMaxSide));
  }
}

std::string framebuffer_status_name(GLenum status) {
  switch (status) {
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "incomplete attachment";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "missing attachment";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "unsupported format combination";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "incomplete multisample";
    default: return "status " + std::to_string(status);
  }
}

// Restores a framebuffer binding when leaving a scope.
class FramebufferBindingGuard {
 public:
  explicit FramebufferBindingGuard(GLenum binding_query, GLenum target) : target_(target) {
    glGetIntegerv(binding_query, &previous_);
  }
  ~FramebufferBindingGuard() { glBindFramebuffer(target_, static_cast<GLuint>(previous_)); }

 private:
  GLenum target_;
  GLint previous_ = 0;
};

}  // namespace

RenderTarget::RenderTarget(int width, int height) {
  check_size(width, height);
  glGenFramebuffers(1, &framebuffer_);
  glGenTextures(1, &colour_texture_);
  glGenRenderbuffers(1, &depth_buffer_);
  try {
    allocate(width, height);
  } catch (...) {
    glDeleteRenderbuffers(1, &depth_buffer_);
    glDeleteTextures(1, &colour_texture_);
    glDeleteFramebuffers(1, &framebuffer_);
    throw;
  }
}

RenderTarget::~RenderTarget() {
  glDeleteRenderbuffers(1, &depth_buffer_);
  glDeleteTextures(1, &colour_texture_);
  glDeleteFramebuffers(1, &framebuffer_);
}

void RenderTarget::resize(int width, int height) {
  check_size(width, height);
  if (width != width_ || height != height_) allocate(width, height);
}

void RenderTarget::allocate(int width, int height) {
  FramebufferBindingGuard guard(GL_DRAW_FRAMEBUFFER_BINDING, GL_DRAW_FRAMEBUFFER);
  GLint previous_texture = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous_texture);
  glBindTexture(GL_TEXTURE_2D, colour_texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous_texture));
  glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_texture_, 0);
  glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_buffer_);
  const GLenum status = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
  throw_on_gl_error("render target allocation");
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("render target " + std::to_string(width) + "x" + std::to_string(height) +
                             " is not complete: " + framebuffer_status_name(status));
  }
  width_ = width;
  height_ = height;
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
}

RgbaImage RenderTarget::read_pixels() const { return read_framebuffer_pixels(framebuffer_, width_, height_); }

RgbaImage read_framebuffer_pixels(unsigned int framebuffer, int width, int height) {
  RgbaImage image(width, height);
  FramebufferBindingGuard guard(GL_READ_FRAMEBUFFER_BINDING, GL_READ_FRAMEBUFFER);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  // The default framebuffer keeps its own read buffer (back when double buffered).
  if (framebuffer != 0) glReadBuffer(GL_COLOR_ATTACHMENT0);
  GLint previous_alignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &previous_alignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
  glPixelStorei(GL_PACK_ALIGNMENT, previous_alignment);
  throw_on_gl_error("reading back framebuffer pixels");
  flip_rows(image);  // GL's first row is the bottom one
  return image;
}

}  // namespace c2g2::viewer
