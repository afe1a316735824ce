// A retarget map's JSON text.
#include "fuzz_input.h"
#include "io/json_document.h"
#include "retarget/retarget_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] {
    c2g2::parse_retarget_map(c2g2::parse_json_document(c2g2::fuzz::input_bytes(data, size), "map.json"), "map.json");
  });
  return 0;
}
