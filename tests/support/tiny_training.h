// A tiny TED Gesture clip dataset and recipes small enough to train every
// stage in seconds, for tests of training, evaluation and the tools.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "training/train_model.h"

namespace c2g2::test {

// Smooth swinging bones, tone-burst audio, two speakers of different bone
// lengths; `test_clips` may be 0.
std::string make_tiny_dataset(const std::string& dir, int train_clips, int val_clips, int test_clips = 0);

// A recipe of `stage` with tiny widths (VQ 16/16/64 codes, diffusion 32 wide,
// 2 heads, 1+1 blocks, 50 steps; FGD features 8), batch 8, checkpoints and
// log rows every 2 steps. `extra` is appended inside the JSON object.
constexpr double kTinyLearningRate = 0.002;  // the tiny recipes' Adam learning rate
std::string write_tiny_recipe(const std::string& path, const std::string& stage, int steps,
                              const std::string& extra = "", double lr = kTinyLearningRate);

TrainOutcome train_tiny(TrainingStage stage, const std::string& data, const std::string& recipe,
                        const std::string& out, const std::string& from = "", int64_t stop_after = 0);

// The float32 weights under `prefix` in a pack's safetensors, by name.
std::map<std::string, std::vector<float>> weights_under(const std::string& pack, const std::string& prefix);

}  // namespace c2g2::test
