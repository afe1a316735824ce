// A clip dataset shard (safetensors) read against a fixed one-shard index:
// one training clip of a TED Expressive dataset with two speakers and sources.
#include "dataset/clip_dataset.h"
#include "fuzz_input.h"
#include "io/safetensors.h"

namespace {

c2g2::ClipDatasetIndex one_shard_index() {
  c2g2::ClipDatasetIndex index;
  index.mean_dir_vec.assign(size_t(index.spec().dir_vec_width()), 0.0f);
  index.speakers = {"a", "b"};
  index.sources = {"take_a", "take_b"};
  index.shards = {{"clips-00000.safetensors", "train", 1}};
  return index;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const c2g2::ClipDatasetIndex index = one_shard_index();
  c2g2::fuzz::read_or_refuse([&] {
    c2g2::decode_clip_shard(c2g2::SafetensorsFile::from_bytes(c2g2::fuzz::input_bytes(data, size), "clips-00000.safetensors"),
                            index, 0);
  });
  return 0;
}
