// The golden-image comparator itself: what passes, what fails, what it
// writes for a reviewer.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "golden_image.h"
#include "render/png_file.h"

namespace c2g2::viewer::testing {
namespace {

namespace fs = std::filesystem;

// A 32×32 picture with a diagonal edge, so a one-pixel shift changes many pixels.
RgbaImage pattern() {
  RgbaImage image(32, 32);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      const bool above = x + y < 32;
      p[0] = above ? 220 : 30;
      p[1] = static_cast<std::uint8_t>(x * 8);
      p[2] = static_cast<std::uint8_t>(y * 8);
      p[3] = 255;
    }
  }
  return image;
}

RgbaImage shifted_right(const RgbaImage& image) {
  RgbaImage shifted = image;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 1; x < image.width; ++x) std::copy(image.pixel(x - 1, y), image.pixel(x - 1, y) + 4, shifted.pixel(x, y));
  }
  return shifted;
}

class GoldenImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("C2G2_UPDATE_GOLDENS");
    dir_ = fs::path(C2G2_TEST_BINARY_DIR) / "golden_image_test" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    golden_ = (dir_ / "golden.png").string();
    out_ = (dir_ / "out").string();
  }
  void TearDown() override { unsetenv("C2G2_UPDATE_GOLDENS"); }

  fs::path dir_;
  std::string golden_;
  std::string out_;
};

TEST_F(GoldenImageTest, IdenticalImagesMatchAndWriteNoImages) {
  write_png_file(golden_, pattern());
  const GoldenResult result = check_golden(pattern(), golden_, {0, 0.0}, out_, "same");
  EXPECT_EQ(result.outcome, GoldenOutcome::kMatches) << result.message;
  EXPECT_EQ(result.differing_pixels, 0u);
  EXPECT_EQ(result.max_channel_difference, 0);
  EXPECT_EQ(result.total_pixels, 32u * 32u);
  EXPECT_FALSE(fs::exists(out_ + "/same.actual.png"));
  EXPECT_FALSE(fs::exists(out_ + "/same.diff.png"));
  EXPECT_TRUE(fs::exists(out_ + "/same.json"));
}

TEST_F(GoldenImageTest, OnePixelOverTheChannelToleranceFailsWithoutAllowance) {
  write_png_file(golden_, pattern());
  RgbaImage actual = pattern();
  actual.pixel(5, 7)[1] = static_cast<std::uint8_t>(actual.pixel(5, 7)[1] + 100);
  const GoldenResult result = check_golden(actual, golden_, {24, 0.0}, out_, "one_pixel");
  EXPECT_EQ(result.outcome, GoldenOutcome::kDiffers) << result.message;
  EXPECT_EQ(result.differing_pixels, 1u);
  EXPECT_EQ(result.max_channel_difference, 100);
  ASSERT_TRUE(fs::exists(result.actual_path));
  ASSERT_TRUE(fs::exists(result.diff_path));
  const RgbaImage diff = read_png_file(result.diff_path);
  EXPECT_GT(diff.pixel(5, 7)[0], 200);  // the differing pixel is bright red
  EXPECT_EQ(diff.pixel(5, 7)[1], 0);
  EXPECT_LT(diff.pixel(6, 7)[0], 100);  // its neighbour is dim grey
  EXPECT_EQ(read_png_file(result.actual_path).pixels, actual.pixels);
  EXPECT_NE(result.message.find("FAILED"), std::string::npos);
  EXPECT_NE(result.message.find(result.diff_path), std::string::npos);
}

TEST_F(GoldenImageTest, OnePixelPassesWithinTheAllowedFraction) {
  write_png_file(golden_, pattern());
  RgbaImage actual = pattern();
  actual.pixel(5, 7)[1] = static_cast<std::uint8_t>(actual.pixel(5, 7)[1] + 100);
  const GoldenResult result = check_golden(actual, golden_, {24, 0.01}, out_, "one_pixel_allowed");  // 1% of 1024
  EXPECT_EQ(result.outcome, GoldenOutcome::kMatches) << result.message;
  EXPECT_EQ(result.differing_pixels, 1u);
}

TEST_F(GoldenImageTest, SmallDifferencesEverywherePassTheChannelTolerance) {
  write_png_file(golden_, pattern());
  RgbaImage actual = pattern();
  for (std::size_t i = 0; i < actual.pixels.size(); i += 4) actual.pixels[i + 2] = static_cast<std::uint8_t>(actual.pixels[i + 2] ^ 7);
  const GoldenResult result = check_golden(actual, golden_, {8, 0.0}, out_, "noise");
  EXPECT_EQ(result.outcome, GoldenOutcome::kMatches) << result.message;
  EXPECT_EQ(result.max_channel_difference, 7);
  EXPECT_EQ(check_golden(actual, golden_, {6, 0.0}, out_, "noise_strict").outcome, GoldenOutcome::kDiffers);
}

TEST_F(GoldenImageTest, AShiftedImageFails) {
  write_png_file(golden_, pattern());
  const GoldenResult result = check_golden(shifted_right(pattern()), golden_, {24, 0.01}, out_, "shifted");
  EXPECT_EQ(result.outcome, GoldenOutcome::kDiffers) << result.message;
  EXPECT_EQ(result.differing_pixels, 31u);  // the diagonal edge moved in every row but the first
}

TEST_F(GoldenImageTest, SizeMismatchFailsAndKeepsTheRender) {
  write_png_file(golden_, RgbaImage(16, 32));
  const GoldenResult result = check_golden(pattern(), golden_, {}, out_, "size");
  EXPECT_EQ(result.outcome, GoldenOutcome::kSizeMismatch);
  EXPECT_FALSE(result.passed());
  EXPECT_NE(result.message.find("16x32"), std::string::npos) << result.message;
  EXPECT_TRUE(fs::exists(result.actual_path));
  EXPECT_THROW(compare_images(pattern(), RgbaImage(16, 32), 0), std::runtime_error);
}

TEST_F(GoldenImageTest, MissingGoldenFailsAndSaysHowToCreateIt) {
  const GoldenResult result = check_golden(pattern(), golden_, {}, out_, "missing");
  EXPECT_EQ(result.outcome, GoldenOutcome::kGoldenMissing);
  EXPECT_FALSE(result.passed());
  EXPECT_NE(result.message.find("C2G2_UPDATE_GOLDENS=1"), std::string::npos) << result.message;
  EXPECT_TRUE(fs::exists(result.actual_path));
}

TEST_F(GoldenImageTest, UpdateModeWritesTheGoldenAndLaterRunsMatchIt) {
  setenv("C2G2_UPDATE_GOLDENS", "1", 1);
  ASSERT_TRUE(update_goldens_requested());
  const GoldenResult updated = check_golden(pattern(), golden_, {}, out_, "update");
  EXPECT_EQ(updated.outcome, GoldenOutcome::kUpdated);
  unsetenv("C2G2_UPDATE_GOLDENS");
  EXPECT_EQ(read_png_file(golden_).pixels, pattern().pixels);
  EXPECT_EQ(check_golden(pattern(), golden_, {0, 0.0}, out_, "update").outcome, GoldenOutcome::kMatches);
}

TEST_F(GoldenImageTest, OnlyTheValueOneRequestsAnUpdate) {
  setenv("C2G2_UPDATE_GOLDENS", "0", 1);
  EXPECT_FALSE(update_goldens_requested());
  setenv("C2G2_UPDATE_GOLDENS", "yes", 1);
  EXPECT_FALSE(update_goldens_requested());
}

TEST_F(GoldenImageTest, UnreadableGoldenThrowsNamingIt) {
  std::ofstream(golden_) << "not a png";
  try {
    check_golden(pattern(), golden_, {}, out_, "corrupt");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(golden_), std::string::npos) << error.what();
  }
}

TEST_F(GoldenImageTest, BadTolerancesAreRefused) {
  EXPECT_THROW(compare_images(pattern(), pattern(), 256), std::runtime_error);
  EXPECT_THROW(compare_images(pattern(), pattern(), -1), std::runtime_error);
  EXPECT_THROW(check_golden(pattern(), golden_, {8, 1.5}, out_, "bad"), std::runtime_error);
}

}  // namespace
}  // namespace c2g2::viewer::testing
