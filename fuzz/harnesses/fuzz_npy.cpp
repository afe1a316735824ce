// One .npy array (an .npz member).
#include "fuzz_input.h"
#include "mocap/npy_array.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] { c2g2::parse_npy(c2g2::fuzz::input_bytes(data, size), "fuzz.npy"); });
  return 0;
}
