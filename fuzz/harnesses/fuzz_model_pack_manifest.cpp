// A model pack's manifest.json text.
#include "fuzz_input.h"
#include "io/model_pack_manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] {
    const c2g2::ModelPackManifest m = c2g2::parse_model_pack_manifest(c2g2::fuzz::input_bytes(data, size), "manifest.json");
    c2g2::require_trained_diffusion(m, "manifest.json");
  });
  return 0;
}
