#include "training/quantizer_state.h"

namespace c2g2 {

void save_quantizer_state(torch::serialize::OutputArchive& archive, const model::QuantizerImpl& q) {
  archive.write("quantizer_initialised", torch::tensor(q.initialised() ? 1 : 0, torch::kInt64));
  if (!q.initialised()) return;
  archive.write("quantizer_code_sum", q.code_sum().cpu(), /*is_buffer=*/true);  // a GPU run's loads anywhere
  archive.write("quantizer_code_count", q.code_count().cpu(), /*is_buffer=*/true);
}

void load_quantizer_state(torch::serialize::InputArchive& archive, model::QuantizerImpl& q) {
  torch::Tensor flag, sum, count;
  archive.read("quantizer_initialised", flag);
  if (flag.item<int64_t>() == 0) {
    q.reset_training_state();
    return;
  }
  archive.read("quantizer_code_sum", sum, /*is_buffer=*/true);
  archive.read("quantizer_code_count", count, /*is_buffer=*/true);
  q.restore_training_state(sum, count);
}

}  // namespace c2g2
