// NumPy .npz archives: a zip (stored or deflated, zip64 allowed; libzip
// checks every member's CRC) whose members are "<key>.npy".
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mocap/npy_array.h"

namespace c2g2 {

struct NpzFile {
  static constexpr uint64_t kMaxFileBytes = uint64_t(4) << 30;
  static constexpr uint64_t kMaxMemberBytes = uint64_t(4) << 30;
  // A deflated member may inflate to at most 64 times its compressed size
  // (real pose arrays shrink 1.1-3x; a zero-filled "zip bomb" 1000x), or to
  // 64 MiB whatever it compresses to, so refusing one never allocates more.
  static constexpr uint64_t kMaxInflationRatio = 64;
  static constexpr uint64_t kInflationAllowanceBytes = uint64_t(64) << 20;

  std::vector<std::string> keys;         // every member, ".npy" removed, archive order
  std::map<std::string, NpyArray> arrays;  // only the keys asked for that exist
};

// Reads the archive and parses the members named in `wanted` (keys without
// ".npy"); absent keys are simply missing from `arrays`. kParse errors name
// the file and the member.
NpzFile read_npz(const std::string& path, const std::vector<std::string>& wanted);
NpzFile parse_npz(const std::string& bytes, const std::string& label, const std::vector<std::string>& wanted);

}  // namespace c2g2
