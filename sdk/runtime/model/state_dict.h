// Loads module parameters and buffers from safetensors by their official
// state-dict names, strictly: every tensor the module has must be present with
// the same shape and dtype, every float value finite and within
// kMaxWeightMagnitude (core/limits.h; kParse otherwise), and every tensor
// under the prefix must be used.
#pragma once

#include <torch/torch.h>

#include <set>
#include <string>
#include <vector>

#include "io/safetensors.h"

namespace c2g2::model {

torch::Tensor tensor_from_view(const TensorView& view);  // a copy, CPU

// The inverse for writing: every parameter and buffer of `module` as a
// safetensors entry named prefix + name, except names starting with one of
// `skip`. The entries point into `keep_alive`, contiguous CPU copies.
void collect_tensors(const torch::nn::Module& module, const std::string& prefix, const std::vector<std::string>& skip,
                     std::vector<TensorToWrite>& out, std::vector<torch::Tensor>& keep_alive);

class StateDictLoader {
 public:
  explicit StateDictLoader(const SafetensorsFile& file) : file_(file) {}

  // Loads `module` from the keys `prefix + name`. Module entries whose name
  // starts with one of `optional` (never-executed parts) may be absent.
  void load(torch::nn::Module& module, const std::string& prefix, const std::vector<std::string>& optional = {});
  void load(torch::Tensor& tensor, const std::string& key);
  // Throws naming every file key that no load() consumed.
  void expect_all_used() const { expect_all_used_under(""); }
  // The same, limited to keys starting with `prefix` (files that also hold
  // other data, such as test inputs).
  void expect_all_used_under(const std::string& prefix) const;

 private:
  const SafetensorsFile& file_;
  std::set<std::string> used_;
};

}  // namespace c2g2::model
