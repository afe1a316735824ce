// Keyframe pins on a take: the exact-hit correction after the repaint
// (sampler/repaint_regions.h says which frames a pin regenerates).
// Repainting with the pinned frame as known latent pulls the decoder towards
// the pose, but the decoder never reproduces a pose exactly, so the remaining
// difference at the pin is spread over the regenerated frames around it with
// a raised-cosine falloff.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "sampler/generation_options.h"

namespace c2g2::sampler {

// Writes each pin into `take` (F×D, model space: unit − mean) and moves the
// regenerated frames within `radius` of it by the decoder's miss at the pin,
// (pin − decoded[pin]) · ½(1 + cos(π·d/(radius + 1))), the weights of
// overlapping pins normalised so they never add up to more than one.
void apply_pins(torch::Tensor& take, const torch::Tensor& decoded, const std::vector<bool>& regenerated,
                const std::vector<KeyframePin>& pins, int64_t radius, const torch::Tensor& mean_dir_vec);

// The pins in model space, written into a copy of `take` (the repaint's
// ground truth).
torch::Tensor with_pins_written(const torch::Tensor& take, const std::vector<KeyframePin>& pins,
                                const torch::Tensor& mean_dir_vec);

}  // namespace c2g2::sampler
