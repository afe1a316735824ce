// NumPy .npy arrays (format versions 1–3), the members of an .npz archive.
// The header is parsed here, not trusted: dtype, shape and fortran_order must
// be present and consistent with the data size. Numeric dtypes of either byte
// order are widened to double; object, string and structured arrays are
// rejected (an object array would need Python's pickle to read).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace c2g2 {

struct NpyArray {
  static constexpr size_t kMaxHeaderBytes = 65536;
  static constexpr size_t kMaxDims = 16;

  std::string descr;           // as in the header, e.g. "<f4"
  std::vector<int64_t> shape;  // () for a scalar
  std::vector<double> values;  // C (row-major) order, also for Fortran files

  int64_t numel() const { return static_cast<int64_t>(values.size()); }
  std::string shape_string() const;  // "(1906, 165)"
};

// `label` names the array in kParse errors ("take.npz:poses.npy").
NpyArray parse_npy(const std::string& bytes, const std::string& label);

}  // namespace c2g2
