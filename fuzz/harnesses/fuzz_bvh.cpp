// BVH text, then forward kinematics over its frames as the importer runs it.
#include "fuzz_input.h"
#include "mocap/bvh_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] {
    const c2g2::Bvh bvh = c2g2::parse_bvh(c2g2::fuzz::input_bytes(data, size), "fuzz.bvh");
    bvh.skeleton();
    c2g2::bvh_world_positions(bvh);
  });
  return 0;
}
