// Reading glTF accessors out of a GltfDocument's buffer. Every index, type
// and byte range is checked first; errors are kParse and begin with `where`
// (the file and what the accessor is for, e.g. "hero.glb: skin 0
// inverseBindMatrices"). Sparse accessors are refused; an accessor without a
// bufferView reads as zeros, as glTF defines.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gltf/gltf_document.h"

namespace c2g2 {

// count × components floats of an accessor of `type` ("SCALAR", "VEC3",
// "MAT4", ...) holding FLOAT or normalised integers (mapped to [0, 1] or
// [-1, 1] as glTF defines). Refuses NaN and infinity.
std::vector<float> read_float_accessor(const GltfDocument& doc, int64_t accessor, const char* type,
                                       const std::string& where);

// count × components values of an accessor of `type` holding UNSIGNED_BYTE,
// UNSIGNED_SHORT or UNSIGNED_INT (vertex indices, skin joints).
std::vector<uint32_t> read_unsigned_accessor(const GltfDocument& doc, int64_t accessor, const char* type,
                                             const std::string& where);

}  // namespace c2g2
