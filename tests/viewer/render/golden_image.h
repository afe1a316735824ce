// Golden-image comparison for render tests (Filament renderdiff style): an
// image matches when at most `allowed_differing_fraction` of its pixels
// differ by more than `max_channel_difference` in any channel. Renders differ
// a little between Mesa versions and CPUs, so goldens are never compared
// byte for byte.
//
// C2G2_UPDATE_GOLDENS=1 in the environment rewrites the goldens with the
// actual renders instead of comparing (see tests/viewer/render/README.md).
#ifndef C2G2_TESTS_VIEWER_RENDER_GOLDEN_IMAGE_H
#define C2G2_TESTS_VIEWER_RENDER_GOLDEN_IMAGE_H

#include <cstddef>
#include <string>

#include "render/rgba_image.h"

namespace c2g2::viewer::testing {

struct GoldenTolerance {
  int max_channel_difference = 24;           // 0..255; larger counts as a differing pixel
  double allowed_differing_fraction = 0.01;  // of all pixels, 0..1
};

struct ImageDifference {
  int max_channel_difference = 0;     // the largest found
  std::size_t differing_pixels = 0;   // over the tolerance's channel difference
  std::size_t total_pixels = 0;
  RgbaImage diff;                     // expected dimmed, differing pixels red (brighter = larger)
};

// Compares two images of the same size. Throws std::runtime_error when the
// sizes differ or `max_channel_difference` is outside 0..255.
ImageDifference compare_images(const RgbaImage& actual, const RgbaImage& expected, int max_channel_difference);

enum class GoldenOutcome {
  kMatches,        // within tolerance
  kDiffers,        // too many differing pixels
  kSizeMismatch,   // golden of another size
  kGoldenMissing,  // no golden file (new test, or not regenerated)
  kUpdated,        // C2G2_UPDATE_GOLDENS=1: the golden was (re)written
};

const char* outcome_name(GoldenOutcome outcome);

struct GoldenResult {
  GoldenOutcome outcome = GoldenOutcome::kGoldenMissing;
  int max_channel_difference = 0;
  std::size_t differing_pixels = 0;
  std::size_t total_pixels = 0;
  std::string message;      // one line: outcome, numbers and the files written
  std::string actual_path;  // written unless the outcome is kMatches or kUpdated
  std::string diff_path;    // written for kDiffers

  bool passed() const { return outcome == GoldenOutcome::kMatches || outcome == GoldenOutcome::kUpdated; }
};

// Whether C2G2_UPDATE_GOLDENS is set to 1.
bool update_goldens_requested();

// Compares `actual` with the PNG at `golden_path`. On failure writes
// <output_dir>/<name>.actual.png and, when the sizes agree,
// <output_dir>/<name>.diff.png; always writes <output_dir>/<name>.json with
// the outcome and numbers. With update_goldens_requested() the golden is
// written instead (atomically). An unreadable golden throws
// std::runtime_error naming it.
GoldenResult check_golden(const RgbaImage& actual, const std::string& golden_path, const GoldenTolerance& tolerance,
                          const std::string& output_dir, const std::string& name);

}  // namespace c2g2::viewer::testing

#endif  // C2G2_TESTS_VIEWER_RENDER_GOLDEN_IMAGE_H
