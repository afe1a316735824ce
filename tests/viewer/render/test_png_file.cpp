// PNG files: round trip, atomic writes, and errors that name the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/png_file.h"

namespace c2g2::viewer {
namespace {

namespace fs = std::filesystem;

class PngFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(C2G2_TEST_BINARY_DIR) / "png_file_test" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  std::string error_of(const std::string& file) const {
    try {
      read_png_file(file);
    } catch (const std::runtime_error& error) {
      return error.what();
    }
    return "";
  }
  fs::path dir_;
};

RgbaImage gradient() {
  RgbaImage image(7, 5);  // odd sizes: no row padding assumptions
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<std::uint8_t>(i * 37);
  return image;
}

TEST_F(PngFileTest, RoundTripsExactly) {
  write_png_file(path("a.png"), gradient());
  const RgbaImage back = read_png_file(path("a.png"));
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.pixels, gradient().pixels);
}

TEST_F(PngFileTest, LeavesNoTemporaryFileAndReplacesAnOldOne) {
  write_png_file(path("a.png"), RgbaImage(3, 3));
  write_png_file(path("a.png"), gradient());
  EXPECT_EQ(read_png_file(path("a.png")).width, 7);
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "a.png");
  }
  EXPECT_EQ(files, 1u);
}

TEST_F(PngFileTest, AFailedWriteNamesThePathAndLeavesNothing) {
  fs::create_directories(path("taken"));  // a folder where the file should go
  try {
    write_png_file(path("taken"), gradient());
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path("taken")), std::string::npos) << error.what();
  }
  EXPECT_TRUE(fs::is_directory(path("taken")));
  for (const auto& entry : fs::directory_iterator(dir_)) EXPECT_EQ(entry.path().filename(), "taken");
  EXPECT_THROW(write_png_file(path("missing/dir/a.png"), gradient()), std::runtime_error);
  EXPECT_THROW(write_png_file(path("empty.png"), RgbaImage()), std::runtime_error);
  EXPECT_FALSE(fs::exists(path("empty.png")));
}

TEST_F(PngFileTest, BadFilesAreRefusedNamingTheFileAndTheProblem) {
  EXPECT_NE(error_of(path("absent.png")).find("cannot open"), std::string::npos);
  std::ofstream(path("empty.png")).close();
  EXPECT_NE(error_of(path("empty.png")).find("empty"), std::string::npos);
  std::ofstream(path("text.png")) << "hello, not an image";
  EXPECT_NE(error_of(path("text.png")).find("not a PNG"), std::string::npos);
  const std::vector<std::uint8_t> bytes = encode_png(gradient());
  std::ofstream(path("truncated.png"), std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), 40);
  const std::string truncated = error_of(path("truncated.png"));
  EXPECT_NE(truncated.find(path("truncated.png")), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("decode"), std::string::npos) << truncated;
}

TEST_F(PngFileTest, ImageSizesAreChecked) {
  EXPECT_THROW(RgbaImage(0, 4), std::runtime_error);
  EXPECT_THROW(RgbaImage(4, RgbaImage::kMaxSide + 1), std::runtime_error);
  RgbaImage image(2, 3);
  image.pixel(0, 0)[0] = 1;
  image.pixel(0, 2)[0] = 3;
  flip_rows(image);
  EXPECT_EQ(image.pixel(0, 0)[0], 3);
  EXPECT_EQ(image.pixel(0, 2)[0], 1);
}

}  // namespace
}  // namespace c2g2::viewer
