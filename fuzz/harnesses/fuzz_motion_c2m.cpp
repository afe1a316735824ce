// .c2m binary motion; an accepted motion must be one the SDK can use.
#include "fuzz_input.h"
#include "motion/motion_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] {
    const c2g2::Motion m = c2g2::decode_motion_c2m(c2g2::fuzz::input_bytes(data, size), "fuzz.c2m");
    m.validate("decoded fuzz.c2m");
    m.joint_positions();
  });
  return 0;
}
