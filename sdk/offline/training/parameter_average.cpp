#include "training/parameter_average.h"

#include <algorithm>
#include <string>

namespace c2g2 {

ParameterAverage::ParameterAverage(std::vector<torch::Tensor> parameters, double decay)
    : parameters_(std::move(parameters)), decay_(decay) {
  torch::NoGradGuard no_grad;
  for (const auto& p : parameters_) average_.push_back(p.detach().clone());
}

double ParameterAverage::effective_decay(double decay, int64_t step) {
  return std::min(decay, static_cast<double>(1 + step) / static_cast<double>(10 + step));
}

void ParameterAverage::update(int64_t step) {
  torch::NoGradGuard no_grad;
  const double d = effective_decay(decay_, step);
  for (size_t i = 0; i < parameters_.size(); ++i) average_[i].mul_(d).add_(parameters_[i].detach(), 1.0 - d);
}

void ParameterAverage::swap() {
  torch::NoGradGuard no_grad;
  for (size_t i = 0; i < parameters_.size(); ++i) {
    torch::Tensor live = parameters_[i].detach().clone();
    parameters_[i].copy_(average_[i]);
    average_[i].copy_(live);
  }
}

void ParameterAverage::save(torch::serialize::OutputArchive& archive) const {
  for (size_t i = 0; i < average_.size(); ++i) archive.write(std::to_string(i), average_[i].cpu());
}

void ParameterAverage::load(torch::serialize::InputArchive& archive) {
  torch::NoGradGuard no_grad;
  for (size_t i = 0; i < average_.size(); ++i) {
    torch::Tensor t;
    archive.read(std::to_string(i), t);
    TORCH_CHECK(t.sizes() == average_[i].sizes(), "parameter average ", i, " has shape ", t.sizes(), ", not ",
                average_[i].sizes());
    average_[i].copy_(t);
  }
}

}  // namespace c2g2
