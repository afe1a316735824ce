// PNG files of RgbaImages (screenshots, golden images).
#ifndef C2G2_VIEWER_RENDER_PNG_FILE_H
#define C2G2_VIEWER_RENDER_PNG_FILE_H

#include <cstdint>
#include <string>
#include <vector>

#include "render/rgba_image.h"

namespace c2g2::viewer {

// Encodes `image` as an RGBA PNG in memory. Throws std::runtime_error for an
// empty image or a failed encode.
std::vector<std::uint8_t> encode_png(const RgbaImage& image);

// Writes `image` to `path` through a temporary file in the same folder and a
// rename, so `path` is never left half written. Throws std::runtime_error
// naming the path and the reason.
void write_png_file(const std::string& path, const RgbaImage& image);

// Reads any PNG (grey, RGB, palette, 16-bit: converted to 8-bit RGBA).
// Throws std::runtime_error naming the path and what is wrong with it.
RgbaImage read_png_file(const std::string& path);

// The same for a PNG or JPEG in memory; `label` names it in errors.
RgbaImage decode_image(const std::uint8_t* data, std::size_t size, const std::string& label);

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_PNG_FILE_H
