// Seed-pose and pin files: a motion file (.c2m by its magic, else JSON) whose
// frames then go through the checks the session runs on seed poses and pins
// (sampler/generation_plan.h), against the default TED Expressive pack.
#include <cstring>

#include "fuzz_input.h"
#include "motion/motion_io.h"
#include "sampler/generation_plan.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const c2g2::ModelPackManifest manifest;
  c2g2::fuzz::read_or_refuse([&] {
    const std::string bytes = c2g2::fuzz::input_bytes(data, size);
    const bool c2m = size >= 8 && std::memcmp(data, "C2G2MOT\0", 8) == 0;
    const c2g2::Motion motion = c2m ? c2g2::decode_motion_c2m(bytes, "seed.c2m") : c2g2::decode_motion_json(bytes, "seed.json");
    const auto width = static_cast<std::ptrdiff_t>(motion.spec().dir_vec_width());
    if (motion.frames >= manifest.n_pre_poses)
      c2g2::check_seed_poses(manifest, {motion.dirs.begin(), motion.dirs.begin() + manifest.n_pre_poses * width});
    for (int64_t f = 0; f < motion.frames; ++f) {
      const auto first = motion.dirs.begin() + f * width;
      c2g2::fuzz::read_or_refuse(
          [&] { c2g2::check_pin_pose(manifest, {first, first + width}, "the pin at frame " + std::to_string(f)); });
    }
  });
  return 0;
}
