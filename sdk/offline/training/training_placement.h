// Where and in what floating-point type a stage trains: its modules, the
// clips and what is derived from them. Random draws are still made on the
// CPU in float32 and then converted, so every placement draws the numbers a
// float32 CPU run does.
#pragma once

#include <torch/torch.h>

namespace c2g2 {

struct TrainingPlacement {
  torch::Dtype dtype = torch::kFloat32;
  torch::Device device = torch::kCPU;
};

// The module's floating-point parameters and buffers in `placement`'s type,
// all of them on its device. (Module::to with a type converts the integer
// buffers too, BatchNorm's num_batches_tracked among them.)
inline void place_module(torch::nn::Module& module, const TrainingPlacement& placement) {
  torch::NoGradGuard no_grad;
  for (auto& p : module.parameters()) p.set_data(p.to(placement.device, placement.dtype));
  for (auto& b : module.buffers())
    b.set_data(b.is_floating_point() ? b.to(placement.device, placement.dtype) : b.to(placement.device));
}

}  // namespace c2g2
