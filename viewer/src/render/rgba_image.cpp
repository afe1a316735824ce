#include "render/rgba_image.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace c2g2::viewer {

RgbaImage::RgbaImage(int width_in, int height_in) {
  if (width_in < 1 || height_in < 1 || width_in > kMaxSide || height_in > kMaxSide) {
    throw std::runtime_error("image size " + std::to_string(width_in) + "x" + std::to_string(height_in) +
                             " is outside 1.." + std::to_string(kMaxSide));
  }
  width = width_in;
  height = height_in;
  pixels.assign(pixel_count() * 4, 0);
}

void flip_rows(RgbaImage& image) {
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 4;
  for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(image.pixels.begin() + top * row_bytes, image.pixels.begin() + (top + 1) * row_bytes,
                     image.pixels.begin() + bottom * row_bytes);
  }
}

}  // namespace c2g2::viewer
