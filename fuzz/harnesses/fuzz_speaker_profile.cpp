// A speaker profile's JSON text; an accepted profile must pass its own check.
#include "fuzz_input.h"
#include "motion/speaker_profile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] {
    c2g2::decode_speaker_profile(c2g2::fuzz::input_bytes(data, size), "speaker.json").validate("decoded speaker.json");
  });
  return 0;
}
