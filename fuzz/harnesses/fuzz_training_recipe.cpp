// A training recipe's JSON text.
#include "fuzz_input.h"
#include "training/training_recipe.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] { c2g2::parse_training_recipe(c2g2::fuzz::input_bytes(data, size), "recipe.json"); });
  return 0;
}
