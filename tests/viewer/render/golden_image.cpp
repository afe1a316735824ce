#include "golden_image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/file_io.h"
#include "render/png_file.h"

namespace c2g2::viewer::testing {

ImageDifference compare_images(const RgbaImage& actual, const RgbaImage& expected, int max_channel_difference) {
  if (max_channel_difference < 0 || max_channel_difference > 255) {
    throw std::runtime_error("max_channel_difference " + std::to_string(max_channel_difference) + " is outside 0..255");
  }
  if (actual.width != expected.width || actual.height != expected.height) {
    throw std::runtime_error("image sizes differ: " + std::to_string(actual.width) + "x" +
                             std::to_string(actual.height) + " against " + std::to_string(expected.width) + "x" +
                             std::to_string(expected.height));
  }
  ImageDifference result;
  result.total_pixels = actual.pixel_count();
  if (actual.empty()) return result;
  result.diff = RgbaImage(actual.width, actual.height);
  for (std::size_t p = 0; p < result.total_pixels; ++p) {
    const std::uint8_t* a = &actual.pixels[p * 4];
    const std::uint8_t* e = &expected.pixels[p * 4];
    int largest = 0;
    for (int c = 0; c < 4; ++c) largest = std::max(largest, std::abs(int(a[c]) - int(e[c])));
    result.max_channel_difference = std::max(result.max_channel_difference, largest);
    std::uint8_t* d = &result.diff.pixels[p * 4];
    if (largest > max_channel_difference) {
      ++result.differing_pixels;
      d[0] = static_cast<std::uint8_t>(std::min(255, 128 + largest));
      d[1] = 0;
      d[2] = 0;
    } else {
      // The expected picture, grey and dim, so the red stands out.
      const std::uint8_t grey = static_cast<std::uint8_t>((int(e[0]) + int(e[1]) + int(e[2])) / 9);
      d[0] = d[1] = d[2] = grey;
    }
    d[3] = 255;
  }
  return result;
}

const char* outcome_name(GoldenOutcome outcome) {
  switch (outcome) {
    case GoldenOutcome::kMatches: return "OK";
    case GoldenOutcome::kDiffers: return "FAILED";
    case GoldenOutcome::kSizeMismatch: return "SIZE_MISMATCH";
    case GoldenOutcome::kGoldenMissing: return "GOLDEN_MISSING";
    case GoldenOutcome::kUpdated: return "UPDATED";
  }
  return "UNKNOWN";
}

bool update_goldens_requested() {
  const char* value = std::getenv("C2G2_UPDATE_GOLDENS");
  return value != nullptr && std::string(value) == "1";
}

namespace {

void write_summary(const GoldenResult& result, const GoldenTolerance& tolerance, const std::string& golden_path,
                   const std::string& path) {
  const nlohmann::json summary = {
      {"outcome", outcome_name(result.outcome)},
      {"golden", golden_path},
      {"max_channel_difference_found", result.max_channel_difference},
      {"differing_pixels", result.differing_pixels},
      {"total_pixels", result.total_pixels},
      {"tolerance", {{"max_channel_difference", tolerance.max_channel_difference},
                     {"allowed_differing_fraction", tolerance.allowed_differing_fraction}}},
      {"actual", result.actual_path},
      {"diff", result.diff_path},
  };
  const std::string text = summary.dump(2) + "\n";
  write_file_atomic(path, text.data(), text.size());
}

}  // namespace

GoldenResult check_golden(const RgbaImage& actual, const std::string& golden_path, const GoldenTolerance& tolerance,
                          const std::string& output_dir, const std::string& name) {
  if (!(tolerance.allowed_differing_fraction >= 0.0 && tolerance.allowed_differing_fraction <= 1.0)) {
    throw std::runtime_error("allowed_differing_fraction must be within 0..1");
  }
  std::filesystem::create_directories(output_dir);
  const std::string base = (std::filesystem::path(output_dir) / name).string();
  GoldenResult result;
  result.total_pixels = actual.pixel_count();

  if (update_goldens_requested()) {
    std::filesystem::create_directories(std::filesystem::path(golden_path).parent_path());
    write_png_file(golden_path, actual);
    result.outcome = GoldenOutcome::kUpdated;
    result.message = std::string("UPDATED ") + golden_path;
    write_summary(result, tolerance, golden_path, base + ".json");
    return result;
  }

  std::error_code error;
  if (!std::filesystem::exists(golden_path, error)) {
    result.outcome = GoldenOutcome::kGoldenMissing;
  } else {
    const RgbaImage expected = read_png_file(golden_path);
    if (expected.width != actual.width || expected.height != actual.height) {
      result.outcome = GoldenOutcome::kSizeMismatch;
      result.message = "golden is " + std::to_string(expected.width) + "x" + std::to_string(expected.height) +
                       ", render is " + std::to_string(actual.width) + "x" + std::to_string(actual.height);
    } else {
      ImageDifference difference = compare_images(actual, expected, tolerance.max_channel_difference);
      result.max_channel_difference = difference.max_channel_difference;
      result.differing_pixels = difference.differing_pixels;
      const double allowed = tolerance.allowed_differing_fraction * static_cast<double>(difference.total_pixels);
      result.outcome = static_cast<double>(difference.differing_pixels) <= allowed ? GoldenOutcome::kMatches
                                                                                   : GoldenOutcome::kDiffers;
      if (result.outcome == GoldenOutcome::kDiffers) {
        result.diff_path = base + ".diff.png";
        write_png_file(result.diff_path, difference.diff);
      }
    }
  }
  if (!result.passed()) {
    result.actual_path = base + ".actual.png";
    write_png_file(result.actual_path, actual);
  }
  std::string numbers = "max channel difference " + std::to_string(result.max_channel_difference) + " (tolerance " +
                        std::to_string(tolerance.max_channel_difference) + "), " +
                        std::to_string(result.differing_pixels) + " of " + std::to_string(result.total_pixels) +
                        " pixels differ (allowed " + std::to_string(tolerance.allowed_differing_fraction * 100.0) + "%)";
  result.message = std::string(outcome_name(result.outcome)) + " " + name + ": " +
                   (result.message.empty() ? numbers : result.message) + "; golden " + golden_path;
  if (!result.actual_path.empty()) result.message += "; actual " + result.actual_path;
  if (!result.diff_path.empty()) result.message += "; diff " + result.diff_path;
  if (result.outcome == GoldenOutcome::kGoldenMissing) {
    result.message += "; create it with C2G2_UPDATE_GOLDENS=1 (tests/viewer/render/README.md)";
  }
  write_summary(result, tolerance, golden_path, base + ".json");
  return result;
}

}  // namespace c2g2::viewer::testing
