// .c2m binary motion.
#include "motion_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_motion_input(data, size, c2g2::decode_motion_c2m, "fuzz.c2m");
  return 0;
}
