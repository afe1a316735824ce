// A preview of chosen frames without a game engine: the skeleton drawn as
// shaded capsules (a small CPU rasteriser with a depth buffer), seen from the
// front, one tile per frame side by side. Bones on the character's left are
// blue, on its right orange, the rest grey; the character's left appears on
// the image's right, as when facing someone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "character/character_skeleton.h"
#include "retarget/map_detection.h"
#include "retarget/retarget_result.h"

namespace c2g2 {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // rows top to bottom, RGB
};

struct PreviewOptions {
  std::vector<int64_t> frames;  // empty: four frames spread over the take
  int tile_width = 256;
  int tile_height = 384;
};

// Throws kInvalidArgument for a frame outside the result or tiles smaller
// than 16 pixels.
RgbImage render_preview(const CharacterSkeleton& skeleton, const BoundRetargetMap& map, const RetargetResult& result,
                        const PreviewOptions& options = {});

// PNG bytes of an image (stb_image_write).
std::string encode_png(const RgbImage& image);

}  // namespace c2g2
