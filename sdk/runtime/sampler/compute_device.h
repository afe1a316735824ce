// Where a run's noise predictor computes: the CPU (the fused kernels or the
// libtorch modules) or a CUDA GPU, when the SDK is built against a libtorch
// with CUDA. Torch-free, for the plan and the C ABI.
#pragma once

#include <optional>
#include <string>

namespace c2g2 {

enum class ComputeDevice { kCpu, kCuda };

const char* compute_device_name(ComputeDevice device);  // "cpu" | "cuda"
std::optional<ComputeDevice> find_compute_device(const std::string& name);
// Throws kInvalidArgument, naming `what`, when the device cannot run here (CUDA
// on a libtorch built without it, or with no GPU visible). Asked by every
// run that builds its sampler (libtorch's answer; the plan is torch-free).
void require_compute_device(ComputeDevice device, const std::string& what);

}  // namespace c2g2
