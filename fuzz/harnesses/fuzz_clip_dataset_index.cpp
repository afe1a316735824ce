// A clip dataset's dataset.json text.
#include "dataset/clip_dataset.h"
#include "fuzz_input.h"
#include "io/json_document.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] {
    const c2g2::ClipDatasetIndex index = c2g2::parse_clip_dataset_index(
        c2g2::parse_json_document(c2g2::fuzz::input_bytes(data, size), "dataset.json"), "dataset.json");
    index.split_counts();
  });
  return 0;
}
