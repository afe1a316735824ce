// Motion JSON text.
#include "motion_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_motion_input(data, size, c2g2::decode_motion_json, "fuzz.json");
  return 0;
}
