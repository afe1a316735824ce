// An off-screen framebuffer (RGBA8 colour texture + depth) the viewport is
// drawn into: shown in the UI with ImGui::Image, read back for screenshots
// and golden-image tests.
#ifndef C2G2_VIEWER_RENDER_RENDER_TARGET_H
#define C2G2_VIEWER_RENDER_RENDER_TARGET_H

#include <cstdint>

#include "render/rgba_image.h"

namespace c2g2::viewer {

class RenderTarget {
 public:
  static constexpr int kMaxSide = 16384;

  // Needs a current context with loaded GL functions. Throws
  // std::runtime_error for a size outside 1..kMaxSide or an incomplete
  // framebuffer.
  RenderTarget(int width, int height);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  // Reallocates the attachments when the size changes (content is lost).
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  float aspect() const { return static_cast<float>(width_) / static_cast<float>(height_); }

  // Binds the framebuffer for drawing and sets the viewport to cover it.
  void bind() const;
  // The GL framebuffer and colour-texture names.
  unsigned int framebuffer() const { return framebuffer_; }
  unsigned int colour_texture() const { return colour_texture_; }
  // For ImGui::Image(id, size, ImVec2(0, 1), ImVec2(1, 0)): GL's first row is
  // the bottom one, so the UVs flip the picture upright.
  void* imgui_texture_id() const { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(colour_texture_)); }

  // The colour attachment, top row first.
  RgbaImage read_pixels() const;

 private:
  void allocate(int width, int height);

  unsigned int framebuffer_ = 0;
  unsigned int colour_texture_ = 0;
  unsigned int depth_buffer_ = 0;
  int width_ = 0;
  int height_ = 0;
};

// Reads width × height RGBA pixels from the colour attachment 0 of
// `framebuffer` (0: the default framebuffer's read buffer), top row first.
RgbaImage read_framebuffer_pixels(unsigned int framebuffer, int width, int height);

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_RENDER_TARGET_H
