#include "sampler/compute_device.h"

namespace c2g2 {

const char* compute_device_name(ComputeDevice device) { return device == ComputeDevice::kCuda ? "cuda" : "cpu"; }

std::optional<ComputeDevice> find_compute_device(const std::string& name) {
  if (name == "cpu") return ComputeDevice::kCpu;
  if (name == "cuda") return ComputeDevice::kCuda;
  return std::nullopt;
}

}  // namespace c2g2
