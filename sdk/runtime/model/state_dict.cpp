#include "model/state_dict.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <utility>

#include "core/error.h"
#include "core/limits.h"
#include "core/number_text.h"

namespace c2g2::model {
namespace {

torch::ScalarType scalar_type(const TensorView& view, const std::string& label) {
  switch (view.dtype) {
    case DType::kF32: return torch::kFloat32;
    case DType::kF64: return torch::kFloat64;
    case DType::kF16: return torch::kFloat16;
    case DType::kBF16: return torch::kBFloat16;
    case DType::kI64: return torch::kInt64;
    case DType::kI32: return torch::kInt32;
    case DType::kI16: return torch::kInt16;
    case DType::kI8: return torch::kInt8;
    case DType::kU8: return torch::kUInt8;
    case DType::kBool: return torch::kBool;
  }
  fail(ErrorCode::kModelIncompatible, label + ": tensor '" + view.name + "' has an unsupported dtype");
}

// The index and value of the first element of a float tensor that is NaN,
// infinite or beyond kMaxWeightMagnitude. One pass without branches per block
// (a few ms for the shipped pack): a bit flip in an exponent would otherwise
// surface as NaN motion only after the whole sampling.
template <typename T>
std::optional<std::pair<int64_t, double>> first_unusable(const TensorView& view) {
  constexpr int64_t kBlock = 4096;
  const auto value = [&](int64_t i) {
    T v;
    std::memcpy(&v, view.data + i * sizeof(T), sizeof(T));
    return v;
  };
  const int64_t n = view.numel();
  for (int64_t begin = 0; begin < n; begin += kBlock) {
    const int64_t end = std::min(n, begin + kBlock);
    bool usable = true;
    for (int64_t i = begin; i < end; ++i) usable &= std::fabs(value(i)) <= T(kMaxWeightMagnitude);  // false for NaN
    if (usable) continue;
    for (int64_t i = begin; i < end; ++i)
      if (!(std::fabs(value(i)) <= T(kMaxWeightMagnitude))) return std::pair<int64_t, double>(i, value(i));
  }
  return std::nullopt;
}

// The models hold F32 weights and I64 counters; F64 is checked alike.
void check_values(const TensorView& view, const std::string& label) {
  const auto bad = view.dtype == DType::kF32   ? first_unusable<float>(view)
                   : view.dtype == DType::kF64 ? first_unusable<double>(view)
                                               : std::nullopt;
  if (!bad) return;
  const double v = bad->second;
  const std::string value = std::isnan(v)   ? "NaN"
                            : std::isinf(v) ? "infinite"
                                            : short_number(v) + ", beyond the limit of ±" + short_number(kMaxWeightMagnitude);
  fail(ErrorCode::kParse, label + ": tensor '" + view.name + "' element " + std::to_string(bad->first) + " is " +
                              value + " (the weights file is damaged)");
}

void copy_into(torch::Tensor& target, const TensorView& view, const std::string& label) {
  const torch::ScalarType type = scalar_type(view, label);
  if (target.scalar_type() != type || target.sizes() != at::IntArrayRef(view.shape))
    fail(ErrorCode::kModelIncompatible,
         label + ": tensor '" + view.name + "' is " + dtype_name(view.dtype) + " " + view.shape_string() +
             ", the model expects " + std::string(c10::toString(target.scalar_type())) + " " +
             c10::str(target.sizes()));
  check_values(view, label);
  torch::NoGradGuard no_grad;
  target.copy_(tensor_from_view(view));
}

}  // namespace

torch::Tensor tensor_from_view(const TensorView& view) {
  torch::Tensor t = torch::empty(view.shape, torch::TensorOptions().dtype(scalar_type(view, "safetensors")));
  if (view.nbytes) std::memcpy(t.data_ptr(), view.data, view.nbytes);
  return t;
}

void StateDictLoader::load(torch::nn::Module& module, const std::string& prefix,
                           const std::vector<std::string>& optional) {
  auto is_optional = [&](const std::string& name) {
    for (const auto& p : optional)
      if (name.rfind(p, 0) == 0) return true;
    return false;
  };
  std::vector<std::string> missing;
  auto load_entries = [&](auto&& entries) {
    for (auto& item : entries) {
      const std::string key = prefix + item.key();
      const TensorView* view = file_.find(key);
      if (!view) {
        if (!is_optional(item.key())) missing.push_back(key);
        continue;
      }
      copy_into(item.value(), *view, file_.label());
      used_.insert(key);
    }
  };
  load_entries(module.named_parameters(/*recurse=*/true));
  load_entries(module.named_buffers(/*recurse=*/true));
  if (!missing.empty()) {
    std::string list;
    for (size_t i = 0; i < missing.size() && i < 8; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 8) list += ", ... (" + std::to_string(missing.size()) + " in all)";
    fail(ErrorCode::kModelIncompatible, file_.label() + ": missing tensors: " + list);
  }
}

void StateDictLoader::load(torch::Tensor& tensor, const std::string& key) {
  copy_into(tensor, file_.at(key), file_.label());
  used_.insert(key);
}

void StateDictLoader::expect_all_used_under(const std::string& prefix) const {
  std::string list;
  size_t count = 0;
  for (const auto& view : file_.tensors()) {
    if (view.name.rfind(prefix, 0) != 0 || used_.count(view.name)) continue;
    if (count < 8) list += (count ? ", " : "") + view.name;
    ++count;
  }
  if (count)
    fail(ErrorCode::kModelIncompatible, file_.label() + ": " + std::to_string(count) +
                                            " tensors do not belong to the model: " + list +
                                            (count > 8 ? ", ..." : ""));
}

void collect_tensors(const torch::nn::Module& module, const std::string& prefix, const std::vector<std::string>& skip,
                     std::vector<TensorToWrite>& out, std::vector<torch::Tensor>& keep_alive) {
  auto add = [&](const std::string& name, const torch::Tensor& t) {
    for (const auto& s : skip)
      if (name.rfind(s, 0) == 0) return;
    torch::Tensor c = t.detach().contiguous().cpu();
    DType dtype;
    if (c.scalar_type() == torch::kFloat32) dtype = DType::kF32;
    else if (c.scalar_type() == torch::kInt64) dtype = DType::kI64;
    else fail(ErrorCode::kInternal, "tensor '" + prefix + name + "' has an unsupported dtype");
    keep_alive.push_back(c);
    out.push_back({prefix + name, dtype, c.sizes().vec(), c.data_ptr()});
  };
  for (const auto& p : module.named_parameters(true)) add(p.key(), p.value());
  for (const auto& b : module.named_buffers(true)) add(b.key(), b.value());
}

}  // namespace c2g2::model
