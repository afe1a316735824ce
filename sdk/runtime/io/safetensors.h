// safetensors reading and writing without libtorch.
// Format: 8-byte little-endian header length N, N bytes of JSON header
// {name: {dtype, shape, data_offsets: [begin, end]}, "__metadata__": {str: str}},
// then the raw little-endian tensor bytes. Every header field is validated
// against the file size before any byte of data is touched.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace c2g2 {

class FileBytes;

enum class DType { kF32, kF64, kF16, kBF16, kI64, kI32, kI16, kI8, kU8, kBool };

const char* dtype_name(DType dtype);
size_t dtype_size(DType dtype);

struct TensorView {
  std::string name;
  DType dtype = DType::kF32;
  std::vector<int64_t> shape;
  const uint8_t* data = nullptr;  // owned by the SafetensorsFile
  size_t nbytes = 0;

  int64_t numel() const;
  std::string shape_string() const;  // "[2, 34, 126]"
};

class SafetensorsFile {
 public:
  static constexpr uint64_t kMaxFileBytes = uint64_t(8) << 30;
  static constexpr uint64_t kMaxHeaderBytes = uint64_t(100) << 20;

  // Reads the file in place (io/mapped_file.h): tensor data is not copied.
  static SafetensorsFile open(const std::string& path);
  // `label` names the source in error messages (a path, "memory", a pak entry).
  static SafetensorsFile from_bytes(std::string bytes, const std::string& label);

  const std::string& label() const { return label_; }
  const std::vector<TensorView>& tensors() const { return tensors_; }
  const std::map<std::string, std::string>& metadata() const { return metadata_; }
  const TensorView* find(const std::string& name) const;
  // Throws a kModelIncompatible error naming the file when absent.
  const TensorView& at(const std::string& name) const;
  // at() plus a dtype and shape check.
  const TensorView& expect(const std::string& name, DType dtype, const std::vector<int64_t>& shape) const;
  // Copies an F32 tensor (or an I64 one for expect_i64) into a vector.
  std::vector<float> floats(const std::string& name) const;
  std::vector<int64_t> int64s(const std::string& name) const;

 private:
  static SafetensorsFile parse(std::shared_ptr<const FileBytes> source, const std::string& label);

  std::string label_;
  std::shared_ptr<const FileBytes> bytes_;
  std::vector<TensorView> tensors_;
  std::map<std::string, size_t> index_;
  std::map<std::string, std::string> metadata_;
};

struct TensorToWrite {
  std::string name;
  DType dtype = DType::kF32;
  std::vector<int64_t> shape;
  const void* data = nullptr;  // contiguous, little-endian, numel * dtype_size bytes
};

// Serialises tensors (in the given order) and metadata; written atomically.
std::string encode_safetensors(const std::vector<TensorToWrite>& tensors,
                               const std::map<std::string, std::string>& metadata);
void write_safetensors(const std::string& path, const std::vector<TensorToWrite>& tensors,
                       const std::map<std::string, std::string>& metadata);

}  // namespace c2g2
