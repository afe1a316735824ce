// The quantiser's EMA statistics are not buffers (the official checkpoints
// do not hold them), so training checkpoints store them separately.
#pragma once

#include <torch/torch.h>

#include "model/quantizer.h"

namespace c2g2 {

void save_quantizer_state(torch::serialize::OutputArchive& archive, const model::QuantizerImpl& quantizer);
void load_quantizer_state(torch::serialize::InputArchive& archive, model::QuantizerImpl& quantizer);

}  // namespace c2g2
