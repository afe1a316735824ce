// The .c2m binary motion format (layout table in docs/formats/motion.md).
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "core/error.h"
#include "io/json_document.h"
#include "motion/crc32.h"
#include "motion/motion_io.h"
#include "motion/provenance_json.h"

namespace c2g2 {
namespace {

constexpr char kMagic[8] = {'C', '2', 'G', '2', 'M', 'O', 'T', '\0'};
constexpr uint32_t kVersion = 1;
constexpr size_t kHeaderBytes = 48;
constexpr size_t kCrcBytes = 4;
constexpr uint64_t kMaxProvenanceBytes = uint64_t(8) << 20;  // JSON text; Motion caps the raw bytes at 1 MiB

// Stable on-disk ids, independent of the C++ enum values.
uint32_t skeleton_id(SkeletonKind kind) { return kind == SkeletonKind::kTedGesture ? 0 : 1; }
uint32_t representation_id(DirRepresentation r) { return r == DirRepresentation::kUnit ? 0 : 1; }

uint64_t align4(uint64_t n) { return (n + 3) & ~uint64_t(3); }

void put_u32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void put_u64(std::string& out, uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
uint32_t get_u32(const std::string& in, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<uint8_t>(in[at + i]);
  return v;
}
uint64_t get_u64(const std::string& in, size_t at) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<uint8_t>(in[at + i]);
  return v;
}

std::string hex32(uint32_t v) {
  char buf[11];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

}  // namespace

uint64_t max_motion_c2m_bytes() {
  int64_t max_bones = 0;
  for (SkeletonKind kind : {SkeletonKind::kTedGesture, SkeletonKind::kTedExpressive})
    max_bones = std::max<int64_t>(max_bones, skeleton_spec(kind).bone_count());
  return align4(kHeaderBytes + kMaxProvenanceBytes) + uint64_t(Motion::kMaxFrames) * uint64_t(max_bones) * 12 +
         kCrcBytes;
}

std::string encode_motion_c2m(const Motion& motion) {
  motion.validate("c2m encoder");
  const std::string provenance = detail::provenance_to_json(motion.provenance).dump();
  if (provenance.size() > kMaxProvenanceBytes)
    fail(ErrorCode::kInvalidArgument, "c2m encoder: provenance JSON is " + std::to_string(provenance.size()) +
                                          " bytes, more than the limit of " + std::to_string(kMaxProvenanceBytes));
  std::string out(kMagic, sizeof kMagic);
  put_u32(out, kVersion);
  put_u32(out, skeleton_id(motion.skeleton));
  put_u32(out, representation_id(motion.representation));
  put_u32(out, static_cast<uint32_t>(motion.spec().bone_count()));
  put_u64(out, static_cast<uint64_t>(motion.frames));
  uint64_t fps_bits = 0;
  std::memcpy(&fps_bits, &motion.fps, sizeof fps_bits);
  put_u64(out, fps_bits);
  put_u32(out, static_cast<uint32_t>(provenance.size()));
  put_u32(out, 0);  // reserved
  out += provenance;
  out.resize(align4(out.size()), '\0');
  out.reserve(out.size() + motion.dirs.size() * 4 + kCrcBytes);
  for (float v : motion.dirs) {
    uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    put_u32(out, bits);
  }
  put_u32(out, crc32(out.data(), out.size()));
  return out;
}

Motion decode_motion_c2m(const std::string& bytes, const std::string& label) {
  auto bad = [&](const std::string& why) -> void {
    fail(ErrorCode::kParse, label + ": not a valid c2m motion file: " + why);
  };
  if (bytes.size() >= sizeof kMagic && std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    bad("wrong magic (expected \"C2G2MOT\\0\")");
  if (bytes.size() < kHeaderBytes + kCrcBytes)
    bad("truncated: " + std::to_string(bytes.size()) + " bytes, less than the " +
        std::to_string(kHeaderBytes + kCrcBytes) + "-byte header and checksum");

  const uint32_t version = get_u32(bytes, 8);
  if (version != kVersion)
    bad("format version " + std::to_string(version) +
        (version > kVersion ? " is newer than this reader (1)" : " is not a valid version"));
  Motion motion;
  const uint32_t skeleton = get_u32(bytes, 12);
  if (skeleton > 1) bad("unknown skeleton id " + std::to_string(skeleton) + " (0 ted_gesture, 1 ted_expressive)");
  motion.skeleton = skeleton == 0 ? SkeletonKind::kTedGesture : SkeletonKind::kTedExpressive;
  const uint32_t representation = get_u32(bytes, 16);
  if (representation > 1)
    bad("unknown representation id " + std::to_string(representation) + " (0 unit, 1 real_length)");
  motion.representation = representation == 0 ? DirRepresentation::kUnit : DirRepresentation::kRealLength;
  const uint32_t bones = get_u32(bytes, 20);
  if (bones != static_cast<uint32_t>(motion.spec().bone_count()))
    bad("header says " + std::to_string(bones) + " bones, skeleton " + motion.spec().name + " has " +
        std::to_string(motion.spec().bone_count()));
  const uint64_t frames = get_u64(bytes, 24);
  if (frames < 1 || frames > static_cast<uint64_t>(Motion::kMaxFrames))
    bad("frame count " + std::to_string(frames) + " is outside [1, " + std::to_string(Motion::kMaxFrames) + "]");
  motion.frames = static_cast<int64_t>(frames);
  const uint64_t fps_bits = get_u64(bytes, 32);
  std::memcpy(&motion.fps, &fps_bits, sizeof fps_bits);
  const uint32_t provenance_bytes = get_u32(bytes, 40);
  if (provenance_bytes > kMaxProvenanceBytes)
    bad("provenance length " + std::to_string(provenance_bytes) + " is more than the limit of " +
        std::to_string(kMaxProvenanceBytes));
  if (get_u32(bytes, 44) != 0) bad("reserved header field is not zero");

  const uint64_t payload_at = align4(kHeaderBytes + provenance_bytes);
  const uint64_t values = frames * bones * 3;
  const uint64_t expected = payload_at + values * 4 + kCrcBytes;
  if (bytes.size() != expected)
    bad("file is " + std::to_string(bytes.size()) + " bytes but its header describes " + std::to_string(expected) +
        (bytes.size() < expected ? " (truncated)" : " (trailing bytes)"));
  const uint32_t stored_crc = get_u32(bytes, bytes.size() - kCrcBytes);
  const uint32_t actual_crc = crc32(bytes.data(), bytes.size() - kCrcBytes);
  if (stored_crc != actual_crc)
    bad("checksum mismatch (stored " + hex32(stored_crc) + ", computed " + hex32(actual_crc) + ")");
  for (uint64_t i = kHeaderBytes + provenance_bytes; i < payload_at; ++i)
    if (bytes[i] != '\0') bad("padding after the provenance is not zero");

  const nlohmann::json provenance = parse_json_document(
      std::string_view(bytes).substr(kHeaderBytes, provenance_bytes), label + ": provenance");
  motion.provenance = detail::provenance_from_json(provenance, label, "provenance");
  motion.dirs.resize(values);
  for (uint64_t i = 0; i < values; ++i) {
    const uint32_t bits = get_u32(bytes, payload_at + i * 4);
    std::memcpy(&motion.dirs[i], &bits, sizeof bits);
  }
  if (auto problem = motion.first_problem()) bad(*problem);
  return motion;
}

}  // namespace c2g2
