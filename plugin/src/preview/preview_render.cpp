#include "preview/preview_render.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/error.h"

namespace c2g2 {
namespace {

enum class Side { kCentre, kLeft, kRight };

const uint8_t kColours[3][3] = {{168, 168, 174}, {60, 110, 220}, {235, 135, 50}};

// Side of each joint: that of the nearest mapped humanoid bone at or above it.
std::vector<Side> joint_sides(const CharacterSkeleton& s, const BoundRetargetMap& map) {
  std::vector<Side> bone_side(size_t(s.joint_count()), Side::kCentre);
  std::vector<char> known(size_t(s.joint_count()), 0);
  for (int b = 0; b < kHumanoidBoneCount; ++b) {
    const int j = map.joint[size_t(b)];
    if (j < 0) continue;
    const std::string name = humanoid_bone_name(static_cast<HumanoidBone>(b));
    bone_side[size_t(j)] = name.rfind("left", 0) == 0 ? Side::kLeft : name.rfind("right", 0) == 0 ? Side::kRight : Side::kCentre;
    known[size_t(j)] = 1;
  }
  for (int j = 0; j < s.joint_count(); ++j) {
    const int p = s.joints[size_t(j)].parent;
    if (!known[size_t(j)] && p >= 0) bone_side[size_t(j)] = bone_side[size_t(p)];
  }
  return bone_side;
}

struct Capsule {
  glm::dvec3 a, b;  // screen x, y (pixels) and depth (pixels, towards the viewer)
  double radius;    // pixels
  Side side;
};

void draw(RgbImage& img, std::vector<float>& depth, int x0, int width, const Capsule& c) {
  const glm::dvec3 light = glm::normalize(glm::dvec3(-0.4, -0.5, 0.8));  // screen y grows downwards
  const int lo_x = std::max(x0, int(std::floor(std::min(c.a.x, c.b.x) - c.radius)));
  const int hi_x = std::min(x0 + width - 1, int(std::ceil(std::max(c.a.x, c.b.x) + c.radius)));
  const int lo_y = std::max(0, int(std::floor(std::min(c.a.y, c.b.y) - c.radius)));
  const int hi_y = std::min(img.height - 1, int(std::ceil(std::max(c.a.y, c.b.y) + c.radius)));
  const glm::dvec2 a(c.a), ab = glm::dvec2(c.b) - a;
  const double len2 = glm::dot(ab, ab);
  for (int y = lo_y; y <= hi_y; ++y)
    for (int x = lo_x; x <= hi_x; ++x) {
      const glm::dvec2 p(x + 0.5, y + 0.5);
      const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
      const glm::dvec2 off = p - (a + t * ab);
      const double d2 = glm::dot(off, off), r2 = c.radius * c.radius;
      if (d2 >= r2) continue;
      const double bulge = std::sqrt(r2 - d2);
      const double z = c.a.z + t * (c.b.z - c.a.z) + bulge;
      float& zbuf = depth[size_t(y) * size_t(img.width) + size_t(x)];
      if (z <= zbuf) continue;
      zbuf = float(z);
      const glm::dvec3 n = glm::normalize(glm::dvec3(off, bulge));
      const double shade = 0.35 + 0.65 * std::max(0.0, glm::dot(n, light));
      uint8_t* px = img.pixels.data() + (size_t(y) * size_t(img.width) + size_t(x)) * 3;
      for (int k = 0; k < 3; ++k) px[k] = uint8_t(std::min(255.0, kColours[int(c.side)][k] * shade));
    }
}

}  // namespace

RgbImage render_preview(const CharacterSkeleton& s, const BoundRetargetMap& map, const RetargetResult& r,
                        const PreviewOptions& options) {
  if (options.tile_width < 16 || options.tile_height < 16 || options.tile_width > 4096 || options.tile_height > 4096)
    fail(ErrorCode::kInvalidArgument, "preview tiles must be 16 to 4096 pixels wide and high");
  std::vector<int64_t> frames = options.frames;
  if (frames.empty())
    for (int k = 0; k < 4; ++k) frames.push_back(std::min(r.frames - 1, r.frames * (2 * k + 1) / 8));
  if (frames.size() > 64) fail(ErrorCode::kInvalidArgument, "a preview shows at most 64 frames");
  for (int64_t f : frames)
    if (f < 0 || f >= r.frames)
      fail(ErrorCode::kInvalidArgument, "preview frame " + std::to_string(f) + " is outside the take (0.." +
                                            std::to_string(r.frames - 1) + ")");
  const glm::dvec3 left = map.character_frame[0], up = map.character_frame[1], forward = map.character_frame[2];
  const std::vector<Side> sides = joint_sides(s, map);
  // One scale for every tile: the rest pose's height fills 85 % of a tile.
  std::vector<glm::dquat> rot;
  std::vector<glm::dvec3> rest;
  s.rest_pose(rot, rest);
  double lo = 1e300, hi = -1e300;
  for (const glm::dvec3& p : rest) {
    lo = std::min(lo, glm::dot(p, up));
    hi = std::max(hi, glm::dot(p, up));
  }
  const double height = std::max(hi - lo, 1e-9);
  const double scale = std::min(0.85 * options.tile_height, 1.6 * options.tile_width) / height;
  const glm::dvec3 centre = rest[0];

  RgbImage img;
  img.width = options.tile_width * int(frames.size());
  img.height = options.tile_height;
  img.pixels.resize(size_t(img.width) * size_t(img.height) * 3);
  for (int y = 0; y < img.height; ++y)  // a soft vertical gradient
    for (int x = 0; x < img.width; ++x) {
      uint8_t* px = img.pixels.data() + (size_t(y) * size_t(img.width) + size_t(x)) * 3;
      const bool border = x % options.tile_width == 0;
      const auto v = uint8_t(border ? 200 : 246 - 22 * y / img.height);
      px[0] = px[1] = v;
      px[2] = uint8_t(std::min(255, v + 4));
    }
  std::vector<float> depth(size_t(img.width) * size_t(img.height), -1e30f);
  for (size_t k = 0; k < frames.size(); ++k) {
    std::vector<glm::dquat> world;
    std::vector<glm::dvec3> pos;
    std::vector<glm::dquat> local(r.rotations.begin() + std::ptrdiff_t(size_t(frames[k]) * size_t(r.joints)),
                                  r.rotations.begin() + std::ptrdiff_t(size_t(frames[k] + 1) * size_t(r.joints)));
    std::vector<glm::dvec3> trans(r.translations.begin() + std::ptrdiff_t(size_t(frames[k]) * size_t(r.joints)),
                                  r.translations.begin() + std::ptrdiff_t(size_t(frames[k] + 1) * size_t(r.joints)));
    s.forward_kinematics(local, world, pos, &trans);
    const int x0 = int(k) * options.tile_width;
    auto screen = [&](const glm::dvec3& p) {
      const glm::dvec3 q = p - centre;
      return glm::dvec3(x0 + 0.5 * options.tile_width + glm::dot(q, left) * scale,
                        0.5 * options.tile_height - (glm::dot(p, up) - 0.5 * (lo + hi)) * scale, glm::dot(q, forward) * scale);
    };
    for (int j = 0; j < s.joint_count(); ++j) {
      const int p = s.joints[size_t(j)].parent;
      if (p < 0) continue;
      const double bone = glm::length(pos[size_t(j)] - pos[size_t(p)]) / height;
      if (bone < 1e-4) continue;
      // Thick torso and limbs, thin fingers.
      const bool torso = sides[size_t(j)] == Side::kCentre && bone > 0.03;
      const double radius = (torso ? 0.055 : std::clamp(0.18 * bone, 0.004, 0.03)) * height * scale;
      draw(img, depth, x0 + 1, options.tile_width - 1, {screen(pos[size_t(p)]), screen(pos[size_t(j)]), radius, sides[size_t(j)]});
    }
  }
  return img;
}

std::string encode_png(const RgbImage& image) {
  std::string out;
  const int ok = stbi_write_png_to_func(
      [](void* context, void* data, int size) { static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size)); },
      &out, image.width, image.height, 3, image.pixels.data(), image.width * 3);
  if (!ok) fail(ErrorCode::kInternal, "PNG encoding failed");
  return out;
}

}  // namespace c2g2
