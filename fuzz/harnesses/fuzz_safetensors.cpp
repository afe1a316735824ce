// safetensors from memory, then every tensor's bytes read as the loaders do.
#include "fuzz_input.h"
#include "io/safetensors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] {
    const c2g2::SafetensorsFile file = c2g2::SafetensorsFile::from_bytes(c2g2::fuzz::input_bytes(data, size), "fuzz.safetensors");
    for (const c2g2::TensorView& t : file.tensors()) {
      if (t.dtype == c2g2::DType::kF32) file.floats(t.name);
      if (t.dtype == c2g2::DType::kI64) file.int64s(t.name);
    }
  });
  return 0;
}
