// A guard on the speaker decoder's real-length output: every bone's length is
// clamped to [ref / r, ref · r] of the reference frame's, its direction kept.
// Ours, not official: at some sampler seeds the decoder makes one bone of one
// frame tens of times too long (docs/default_model.md); a character rig that
// takes the lengths would stretch visibly. Bones of zero reference length and
// zero output vectors are left as they are.
#pragma once

#include <torch/torch.h>

namespace c2g2::model {

// `real`: B×T×D real-length bone vectors (D = 3 per bone); `reference_frame`:
// B×D. Returns the bounded vectors; max_ratio must be > 1.
torch::Tensor bound_bone_lengths(const torch::Tensor& real, const torch::Tensor& reference_frame, double max_ratio);

// Whether a measured length ratio sits on the bound (the guard moved it there).
bool on_bone_length_bound(double length_ratio, double max_ratio);

}  // namespace c2g2::model
