#include "gltf/gltf_accessor.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "gltf/gltf_json_types.h"

namespace c2g2 {
namespace {

using ojson = nlohmann::ordered_json;

constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125,
              kFloat = 5126;

int components_of(const std::string& type) {
  static const std::pair<const char*, int> kTypes[] = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
                                                       {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
  for (const auto& [name, components] : kTypes)
    if (type == name) return components;
  return 0;
}

int bytes_of(int component_type) {
  switch (component_type) {
    case kByte:
    case kUnsignedByte: return 1;
    case kShort:
    case kUnsignedShort: return 2;
    case kUnsignedInt:
    case kFloat: return 4;
    default: return 0;
  }
}

// Where an accessor's elements lie in the document's buffer.
struct AccessorView {
  const uint8_t* data = nullptr;  // first element; nullptr: no bufferView (all zeros)
  size_t count = 0;
  size_t stride = 0;
  int components = 0;
  int component_type = 0;
  bool normalized = false;
};

AccessorView view_of(const GltfDocument& doc, int64_t index, const char* type, const std::string& where) {
  const ojson& a = doc.item("accessors", index, where);
  const std::string name = where + " (accessor " + std::to_string(index) + ")";
  if (a.contains("sparse")) fail(ErrorCode::kParse, name + " is sparse, which is not supported");
  if (a.value("type", std::string()) != type)
    fail(ErrorCode::kParse, name + " is " + a.value("type", std::string("untyped")) + ", expected " + type);
  AccessorView v;
  v.components = components_of(type);
  v.component_type = a.value("componentType", 0);
  v.normalized = a.value("normalized", false);
  const int64_t count = a.value("count", int64_t(-1));
  const int component_bytes = bytes_of(v.component_type);
  if (count < 0) fail(ErrorCode::kParse, name + " has no count");
  if (component_bytes == 0)
    fail(ErrorCode::kParse, name + " has an unsupported component type " + std::to_string(v.component_type));
  v.count = size_t(count);
  if (!a.contains("bufferView")) return v;

  const int64_t view_index = a.at("bufferView").get<int64_t>();
  const ojson& bv = doc.item("bufferViews", view_index, name);
  const size_t element = size_t(component_bytes) * size_t(v.components);
  v.stride = bv.value("byteStride", size_t(0));
  if (v.stride == 0) v.stride = element;
  if (v.stride < element) fail(ErrorCode::kParse, name + " has a byte stride smaller than its elements");
  const size_t offset = a.value("byteOffset", size_t(0));
  const size_t view_length = bv.value("byteLength", size_t(0));
  if (v.count > 0) {
    const size_t available = offset <= view_length ? view_length - offset : 0;  // written so nothing overflows
    if (offset > view_length || element > available || v.count - 1 > (available - element) / v.stride)
      fail(ErrorCode::kParse, name + " reads past the end of buffer view " + std::to_string(view_index) + " (" +
                                  std::to_string(v.count) + " elements from byte " + std::to_string(offset) + " of a " +
                                  std::to_string(view_length) + "-byte view)");
    // GltfDocument checks every bufferView against the buffer.
    v.data = doc.bin.data() + bv.value("byteOffset", size_t(0)) + offset;
  }
  return v;
}

template <typename T>
T load(const uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof value);
  return value;
}

// Component `k` of element `i`, normalised integers mapped as glTF defines.
float float_component(const AccessorView& v, size_t i, int k) {
  const uint8_t* at = v.data + i * v.stride;
  switch (v.component_type) {
    case kFloat: return load<float>(at + 4 * k);
    case kUnsignedByte: return at[k] / 255.0f;
    case kByte: return std::max(load<int8_t>(at + k) / 127.0f, -1.0f);
    case kUnsignedShort: return load<uint16_t>(at + 2 * k) / 65535.0f;
    case kShort: return std::max(load<int16_t>(at + 2 * k) / 32767.0f, -1.0f);
    default: return std::numeric_limits<float>::quiet_NaN();
  }
}

uint32_t unsigned_component(const AccessorView& v, size_t i, int k) {
  const uint8_t* at = v.data + i * v.stride;
  switch (v.component_type) {
    case kUnsignedByte: return at[k];
    case kUnsignedShort: return load<uint16_t>(at + 2 * k);
    default: return load<uint32_t>(at + 4 * k);
  }
}

template <typename T, typename Component>
std::vector<T> read_values(const AccessorView& v, Component component) {
  std::vector<T> out(v.count * size_t(v.components), T(0));
  if (!v.data) return out;
  for (size_t i = 0; i < v.count; ++i)
    for (int k = 0; k < v.components; ++k) out[i * size_t(v.components) + size_t(k)] = component(v, i, k);
  return out;
}

}  // namespace

std::vector<float> read_float_accessor(const GltfDocument& doc, int64_t accessor, const char* type,
                                       const std::string& where) {
  return json_types_checked(where, [&] {
    const AccessorView v = view_of(doc, accessor, type, where);
    if (v.component_type != kFloat && !v.normalized)
      fail(ErrorCode::kParse, where + " (accessor " + std::to_string(accessor) + ") is not float or normalised integer data");
    std::vector<float> out = read_values<float>(v, float_component);
    for (size_t i = 0; i < out.size(); ++i)
      if (!std::isfinite(out[i]))
        fail(ErrorCode::kParse, where + " (accessor " + std::to_string(accessor) + ") element " +
                                    std::to_string(i / size_t(v.components)) + " is not finite");
    return out;
  });
}

std::vector<uint32_t> read_unsigned_accessor(const GltfDocument& doc, int64_t accessor, const char* type,
                                             const std::string& where) {
  return json_types_checked(where, [&] {
    const AccessorView v = view_of(doc, accessor, type, where);
    if (v.component_type != kUnsignedByte && v.component_type != kUnsignedShort && v.component_type != kUnsignedInt)
      fail(ErrorCode::kParse, where + " (accessor " + std::to_string(accessor) + ") must hold unsigned integers");
    return read_values<uint32_t>(v, unsigned_component);
  });
}

}  // namespace c2g2
