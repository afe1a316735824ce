// An 8-bit RGBA picture in memory, top row first (as PNG files store it).
#ifndef C2G2_VIEWER_RENDER_RGBA_IMAGE_H
#define C2G2_VIEWER_RENDER_RGBA_IMAGE_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace c2g2::viewer {

struct RgbaImage {
  static constexpr int kMaxSide = 16384;

  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width × height × 4, row-major, top row first

  RgbaImage() = default;
  // A transparent black image; throws std::runtime_error for sides outside 1..kMaxSide.
  RgbaImage(int width, int height);

  bool empty() const { return width == 0 || height == 0; }
  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  std::uint8_t* pixel(int x, int y) { return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
  const std::uint8_t* pixel(int x, int y) const {
    return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

// Swaps rows top to bottom (GL reads pixels bottom row first).
void flip_rows(RgbaImage& image);

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_RGBA_IMAGE_H
