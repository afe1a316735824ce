// A mocap joint map's JSON text (the import's source joint → TED joint rules).
#include "fuzz_input.h"
#include "io/json_document.h"
#include "mocap/joint_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] {
    c2g2::parse_joint_map(c2g2::parse_json_document(c2g2::fuzz::input_bytes(data, size), "joints.json"), "joints.json");
  });
  return 0;
}
