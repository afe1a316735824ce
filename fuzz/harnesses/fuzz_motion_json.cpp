// Motion JSON text; an accepted motion must be one the SDK can use.
#include "fuzz_input.h"
#include "motion/motion_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] {
    const c2g2::Motion m = c2g2::decode_motion_json(c2g2::fuzz::input_bytes(data, size), "fuzz.json");
    m.validate("decoded fuzz.json");
    m.joint_positions();
  });
  return 0;
}
