#include "io/safetensors.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/json_document.h"
#include "io/mapped_file.h"

namespace c2g2 {
namespace {

struct DTypeInfo {
  DType dtype;
  const char* name;
  size_t size;
};
constexpr DTypeInfo kDTypes[] = {
    {DType::kF32, "F32", 4},  {DType::kF64, "F64", 8}, {DType::kF16, "F16", 2},
    {DType::kBF16, "BF16", 2}, {DType::kI64, "I64", 8}, {DType::kI32, "I32", 4},
    {DType::kI16, "I16", 2},  {DType::kI8, "I8", 1},   {DType::kU8, "U8", 1},
    {DType::kBool, "BOOL", 1},
};

const DTypeInfo* dtype_by_name(const std::string& name) {
  for (const auto& info : kDTypes)
    if (name == info.name) return &info;
  return nullptr;
}

std::string shape_to_string(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

}  // namespace

const char* dtype_name(DType dtype) {
  for (const auto& info : kDTypes)
    if (info.dtype == dtype) return info.name;
  return "?";
}

size_t dtype_size(DType dtype) {
  for (const auto& info : kDTypes)
    if (info.dtype == dtype) return info.size;
  return 0;
}

int64_t TensorView::numel() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

std::string TensorView::shape_string() const { return shape_to_string(shape); }

SafetensorsFile SafetensorsFile::open(const std::string& path) { return parse(map_file(path, kMaxFileBytes), path); }

SafetensorsFile SafetensorsFile::from_bytes(std::string bytes, const std::string& label) {
  return parse(own_bytes(std::move(bytes)), label);
}

SafetensorsFile SafetensorsFile::parse(std::shared_ptr<const FileBytes> source, const std::string& label) {
  auto bad = [&](const std::string& why) -> void {
    fail(ErrorCode::kParse, label + ": not a valid safetensors file: " + why);
  };
  SafetensorsFile file;
  file.label_ = label;
  const uint8_t* bytes = source->data();
  const size_t size = source->size();
  if (size < 8) bad("shorter than its 8-byte header length (" + std::to_string(size) + " bytes)");
  uint64_t header_len = 0;
  for (int i = 7; i >= 0; --i) header_len = (header_len << 8) | bytes[i];
  if (header_len > kMaxHeaderBytes || header_len > size - 8)
    bad("header length " + std::to_string(header_len) + " exceeds the file size " + std::to_string(size));
  const nlohmann::json header = parse_json_document(
      std::string_view(reinterpret_cast<const char*>(bytes) + 8, static_cast<size_t>(header_len)), label + ": header");
  if (!header.is_object()) bad("header is not a JSON object");
  const uint64_t data_begin = 8 + header_len;
  const uint64_t data_size = size - data_begin;
  file.bytes_ = std::move(source);
  const uint8_t* base = bytes + data_begin;

  std::vector<std::pair<uint64_t, uint64_t>> ranges;
  for (auto it = header.begin(); it != header.end(); ++it) {
    const std::string& name = it.key();
    const auto& entry = it.value();
    if (name == "__metadata__") {
      if (!entry.is_object()) bad("__metadata__ is not an object");
      for (auto m = entry.begin(); m != entry.end(); ++m) {
        if (!m.value().is_string()) bad("__metadata__ value '" + m.key() + "' is not a string");
        file.metadata_[m.key()] = m.value().get<std::string>();
      }
      continue;
    }
    const std::string where = "tensor '" + name + "': ";
    if (!entry.is_object()) bad(where + "entry is not an object");
    if (!entry.contains("dtype") || !entry["dtype"].is_string()) bad(where + "missing dtype");
    const DTypeInfo* info = dtype_by_name(entry["dtype"].get<std::string>());
    if (!info) bad(where + "unsupported dtype " + entry["dtype"].get<std::string>());
    if (!entry.contains("shape") || !entry["shape"].is_array()) bad(where + "missing shape");
    if (!entry.contains("data_offsets") || !entry["data_offsets"].is_array() || entry["data_offsets"].size() != 2)
      bad(where + "data_offsets must be [begin, end]");
    TensorView view;
    view.name = name;
    view.dtype = info->dtype;
    uint64_t numel = 1;
    for (const auto& d : entry["shape"]) {
      if (!d.is_number_unsigned()) bad(where + "shape entries must be non-negative integers");
      const uint64_t dim = d.get<uint64_t>();
      if (dim > (uint64_t(1) << 40) || (dim != 0 && numel > (uint64_t(1) << 40) / dim))
        bad(where + "absurd shape");
      numel *= dim;
      view.shape.push_back(static_cast<int64_t>(dim));
    }
    for (const auto& o : entry["data_offsets"])
      if (!o.is_number_unsigned()) bad(where + "data_offsets must be non-negative integers");
    const uint64_t begin = entry["data_offsets"][0].get<uint64_t>();
    const uint64_t end = entry["data_offsets"][1].get<uint64_t>();
    if (begin > end || end > data_size)
      bad(where + "data range [" + std::to_string(begin) + ", " + std::to_string(end) + ") lies outside the " +
          std::to_string(data_size) + " data bytes (truncated file?)");
    if (end - begin != numel * info->size)
      bad(where + "holds " + std::to_string(end - begin) + " bytes but " + info->name + " " +
          shape_to_string(view.shape) + " needs " + std::to_string(numel * info->size));
    view.data = base + begin;
    view.nbytes = static_cast<size_t>(end - begin);
    ranges.emplace_back(begin, end);
    file.index_[name] = file.tensors_.size();
    file.tensors_.push_back(std::move(view));
  }
  std::sort(ranges.begin(), ranges.end());
  for (size_t i = 1; i < ranges.size(); ++i)
    if (ranges[i].first < ranges[i - 1].second && ranges[i].first != ranges[i].second)
      bad("tensor data ranges overlap");
  // Keep tensors in file order (the order of their data), as writers emit them.
  std::sort(file.tensors_.begin(), file.tensors_.end(),
            [](const TensorView& a, const TensorView& b) { return a.data < b.data; });
  for (size_t i = 0; i < file.tensors_.size(); ++i) file.index_[file.tensors_[i].name] = i;
  return file;
}

const TensorView* SafetensorsFile::find(const std::string& name) const {
  auto it = index_.find(name);
  return it == index_.end() ? nullptr : &tensors_[it->second];
}

const TensorView& SafetensorsFile::at(const std::string& name) const {
  const TensorView* view = find(name);
  if (!view) fail(ErrorCode::kModelIncompatible, label_ + ": tensor '" + name + "' is missing");
  return *view;
}

const TensorView& SafetensorsFile::expect(const std::string& name, DType dtype,
                                          const std::vector<int64_t>& shape) const {
  const TensorView& view = at(name);
  if (view.dtype != dtype || view.shape != shape)
    fail(ErrorCode::kModelIncompatible, label_ + ": tensor '" + name + "' is " + dtype_name(view.dtype) + " " +
                                            view.shape_string() + ", expected " + dtype_name(dtype) + " " +
                                            shape_to_string(shape));
  return view;
}

std::vector<float> SafetensorsFile::floats(const std::string& name) const {
  const TensorView& view = at(name);
  if (view.dtype != DType::kF32)
    fail(ErrorCode::kModelIncompatible, label_ + ": tensor '" + name + "' is " + dtype_name(view.dtype) + ", expected F32");
  std::vector<float> out(static_cast<size_t>(view.numel()));
  if (!out.empty()) std::memcpy(out.data(), view.data, view.nbytes);
  return out;
}

std::vector<int64_t> SafetensorsFile::int64s(const std::string& name) const {
  const TensorView& view = at(name);
  if (view.dtype != DType::kI64)
    fail(ErrorCode::kModelIncompatible, label_ + ": tensor '" + name + "' is " + dtype_name(view.dtype) + ", expected I64");
  std::vector<int64_t> out(static_cast<size_t>(view.numel()));
  if (!out.empty()) std::memcpy(out.data(), view.data, view.nbytes);
  return out;
}

std::string encode_safetensors(const std::vector<TensorToWrite>& tensors,
                               const std::map<std::string, std::string>& metadata) {
  nlohmann::ordered_json header = nlohmann::ordered_json::object();
  if (!metadata.empty()) header["__metadata__"] = metadata;
  uint64_t offset = 0;
  for (const auto& t : tensors) {
    uint64_t numel = 1;
    for (int64_t d : t.shape) {
      if (d < 0) fail(ErrorCode::kInvalidArgument, "safetensors: tensor '" + t.name + "' has a negative dimension");
      numel *= static_cast<uint64_t>(d);
    }
    const uint64_t nbytes = numel * dtype_size(t.dtype);
    header[t.name] = {{"dtype", dtype_name(t.dtype)}, {"shape", t.shape}, {"data_offsets", {offset, offset + nbytes}}};
    offset += nbytes;
  }
  std::string json = header.dump();
  json.append((8 - json.size() % 8) % 8, ' ');
  std::string out;
  out.reserve(8 + json.size() + offset);
  uint64_t len = json.size();
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((len >> (8 * i)) & 0xff));
  out += json;
  for (const auto& t : tensors) {
    uint64_t numel = 1;
    for (int64_t d : t.shape) numel *= static_cast<uint64_t>(d);
    out.append(static_cast<const char*>(t.data), numel * dtype_size(t.dtype));
  }
  return out;
}

void write_safetensors(const std::string& path, const std::vector<TensorToWrite>& tensors,
                       const std::map<std::string, std::string>& metadata) {
  write_file_atomic(path, encode_safetensors(tensors, metadata));
}

}  // namespace c2g2
