#include "sampler/device_noise_predictor.h"

#include "core/error.h"
#include "sampler/compute_device.h"

namespace c2g2 {

void require_compute_device(ComputeDevice device, const std::string& what) {
  if (device == ComputeDevice::kCuda && !torch::cuda::is_available())
    fail(ErrorCode::kInvalidArgument, what + ": CUDA is not available (this build's libtorch has no CUDA support, or no "
                                         "GPU is visible); build against a CUDA libtorch (docs/performance.md) or use cpu");
}

namespace sampler {

DeviceNoisePredictor::DeviceNoisePredictor(const model::NoisePredictorImpl& net, const model::ModelDims& dims,
                                           torch::Device device)
    : device_(device), net_(dims) {
  torch::NoGradGuard no_grad;
  const auto source = net.named_parameters(), source_buffers = net.named_buffers();
  for (auto& p : net_->named_parameters()) p.value().copy_(source[p.key()]);
  for (auto& b : net_->named_buffers()) b.value().copy_(source_buffers[b.key()]);
  net_->eval();
  net_->to(device_);
}

torch::Tensor DeviceNoisePredictor::forward(const torch::Tensor& x_t, const torch::Tensor& beta,
                                            const torch::Tensor& device_context) const {
  torch::NoGradGuard no_grad;
  return net_.ptr()->forward(x_t.to(device_), beta.to(device_), device_context).to(torch::kCPU);
}

}  // namespace sampler
}  // namespace c2g2
