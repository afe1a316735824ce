// Keyframe pins on a take: which frames a pin makes the sampler regenerate,
// and the exact-hit correction afterwards. Repainting with the pinned frame
// as known latent pulls the decoder towards the pose, but the decoder never
// reproduces a pose exactly, so the remaining difference at the pin is spread
// over the regenerated frames around it with a raised-cosine falloff.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "sampler/generation_options.h"

namespace c2g2::sampler {

// The pins checked against a take of `frames` frames (inside it, one per
// frame, pose_dim finite values, no zero-length bone); only the pins inside
// [begin, end) are returned. Poses are used as given, not normalised: the
// decoder's own frames are not exactly unit length either, and a pin taken
// from a take must reproduce that frame exactly.
std::vector<KeyframePin> checked_pins(const GenerationOptions& options, int64_t frames, int64_t pose_dim,
                                      int64_t begin, int64_t end);

// Frames a pin regenerates: [frame − radius, frame + radius] within the take,
// the pinned frames themselves excluded (they are known).
std::vector<bool> pin_regions(const std::vector<KeyframePin>& pins, int64_t radius, int64_t frames);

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
