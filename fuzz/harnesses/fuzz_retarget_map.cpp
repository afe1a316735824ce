// A retarget map's JSON text.
#include "fuzz_input.h"
#include "retarget/retarget_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] { c2g2::decode_retarget_map(c2g2::fuzz::input_bytes(data, size), "fuzz_map.json"); });
  return 0;
}
