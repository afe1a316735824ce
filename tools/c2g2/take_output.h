// What generating one take shares between `c2g2 generate` and `c2g2 batch`:
// the sampler settings put onto a session, and where the take goes (a motion
// file, or with a .glb / .gltf / .bvh output a character, through a retarget
// job), checked before the sampling and written all or none.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "audio/waveform.h"
#include "engine/gesture_session.h"
#include "motion/motion.h"

namespace c2g2::cli {

// Unset fields keep the model pack's sampler_defaults.
struct SamplerSettings {
  std::optional<std::string> sampler;  // "ddpm" or "ddim"
  int64_t steps = 0;                   // 0: the sampler's default
  std::optional<double> eta;
  std::optional<double> guidance;
  std::optional<uint64_t> seed;
  int threads = 0;  // 0: all cores
  std::string isa;  // empty or "native": no cap of the run's own
  std::string precision;  // empty or "default": $C2G2_PRECISION, else fp32
  std::string device;     // empty or "cpu", or "cuda"
};

// Sets every one of them (an unset one back to the pack's default), so a
// session used for one take after another carries nothing over.
void apply_sampler_settings(GestureSession& session, const SamplerSettings& settings);

struct TakeOutput {
  std::string out;        // .json / .c2m (a motion) or .glb / .gltf / .bvh (a character)
  std::string character;  // with a character output; empty: the built-in mannequin
  std::string map_file;   // with a character output; empty: detected
  std::string preview;    // with a character output: a PNG of four frames
  bool allow_outside_uris = false;
  bool joints = false;  // with a motion output: joint positions too
  std::string report;   // with a character output: how the map was found and bound, as JSON
  bool animates() const;
};

// Everything writing the take checks before it exists: the options, the
// output locations, the character and its map. Throws naming what is at fault.
void check_take_output(const TakeOutput& output);

struct WrittenTake {
  std::vector<std::string> files;  // in the order written
  std::string report;              // a character output's retarget report, for the user; empty for a motion
};

// Writes `motion`, all files or none. With a character output the
// animation's markers come from `unit` (the unit take) and `heard` (the speech).
WrittenTake write_take(const TakeOutput& output, const Motion& motion, const Motion& unit, const Waveform& heard);

}  // namespace c2g2::cli
