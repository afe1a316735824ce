#include "render/png_file.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>

#include "io/file_io.h"

namespace c2g2::viewer {

namespace {

void append_to_vector(void* context, void* data, int size) {
  auto* bytes = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* begin = static_cast<const std::uint8_t*>(data);
  bytes->insert(bytes->end(), begin, begin + size);
}

bool has_png_signature(const std::vector<std::uint8_t>& bytes) {
  static const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  return bytes.size() >= 8 && std::equal(signature, signature + 8, bytes.begin());
}

}  // namespace

std::vector<std::uint8_t> encode_png(const RgbaImage& image) {
  if (image.empty() || image.pixels.size() != image.pixel_count() * 4) {
    throw std::runtime_error("cannot encode a PNG of an empty or inconsistent " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " image");
  }
  std::vector<std::uint8_t> bytes;
  if (stbi_write_png_to_func(append_to_vector, &bytes, image.width, image.height, 4, image.pixels.data(),
                             image.width * 4) == 0) {
    throw std::runtime_error("PNG encoding of a " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " image failed");
  }
  return bytes;
}

void write_png_file(const std::string& path, const RgbaImage& image) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = encode_png(image);
  } catch (const std::exception& error) {
    throw std::runtime_error(path + ": " + error.what());
  }
  write_file_atomic(path, bytes.data(), bytes.size());
}

RgbaImage read_png_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot open the PNG file");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw std::runtime_error(path + ": reading the PNG file failed");
  if (bytes.empty()) throw std::runtime_error(path + ": the PNG file is empty");
  if (!has_png_signature(bytes)) throw std::runtime_error(path + ": not a PNG file (no PNG signature)");
  return decode_image(bytes.data(), bytes.size(), path);
}

RgbaImage decode_image(const std::uint8_t* data, std::size_t size, const std::string& label) {
  if (data == nullptr || size == 0) throw std::runtime_error(label + ": the image is empty");
  if (size > static_cast<std::size_t>(INT32_MAX)) throw std::runtime_error(label + ": the image is over 2 GiB");
  const int length = static_cast<int>(size);
  int width = 0, height = 0, channels = 0;
  if (stbi_info_from_memory(data, length, &width, &height, &channels) == 0) {
    throw std::runtime_error(label + ": cannot read the image header: " + stbi_failure_reason());
  }
  if (width < 1 || height < 1 || width > RgbaImage::kMaxSide || height > RgbaImage::kMaxSide) {
    throw std::runtime_error(label + ": image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(RgbaImage::kMaxSide));
  }
  std::unique_ptr<stbi_uc, void (*)(void*)> decoded(
      stbi_load_from_memory(data, length, &width, &height, &channels, 4), stbi_image_free);
  if (!decoded) throw std::runtime_error(label + ": cannot decode the image: " + stbi_failure_reason());
  RgbaImage image(width, height);
  std::copy(decoded.get(), decoded.get() + image.pixels.size(), image.pixels.begin());
  return image;
}

}  // namespace c2g2::viewer
