#include "gltf/node_transform.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"

namespace c2g2 {
namespace {

template <size_t N>
std::array<double, N> numbers(const nlohmann::ordered_json& node, const char* key, const std::string& label) {
  const auto& v = node[key];
  if (!v.is_array() || v.size() != N) fail(ErrorCode::kParse, label + ": " + key + " must hold " + std::to_string(N) + " numbers");
  std::array<double, N> out;
  for (size_t i = 0; i < N; ++i) {
    if (!v[i].is_number()) fail(ErrorCode::kParse, label + ": " + key + " must hold numbers");
    out[i] = v[i].get<double>();
    if (!std::isfinite(out[i])) fail(ErrorCode::kParse, label + ": " + key + " must hold finite numbers");
  }
  return out;
}

}  // namespace

glm::dmat4 NodeTransform::matrix() const {
  return glm::translate(glm::dmat4(1.0), translation) * glm::mat4_cast(rotation) * glm::scale(glm::dmat4(1.0), scale);
}

NodeTransform decompose(const glm::dmat4& m) {
  NodeTransform out;
  out.translation = glm::dvec3(m[3]);
  glm::dmat3 basis(m);
  out.scale = {glm::length(basis[0]), glm::length(basis[1]), glm::length(basis[2])};
  if (glm::determinant(basis) < 0) out.scale.x = -out.scale.x;
  for (int i = 0; i < 3; ++i)
    if (out.scale[i] != 0) basis[i] /= out.scale[i];
  out.rotation = glm::normalize(glm::quat_cast(basis));
  return out;
}

NodeTransform node_transform(const nlohmann::ordered_json& node, const std::string& label) {
  if (node.contains("matrix")) {
    const auto m = numbers<16>(node, "matrix", label);
    glm::dmat4 mat;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) mat[c][r] = m[size_t(c * 4 + r)];
    return decompose(mat);
  }
  NodeTransform out;
  if (node.contains("translation")) {
    const auto t = numbers<3>(node, "translation", label);
    out.translation = {t[0], t[1], t[2]};
  }
  if (node.contains("rotation")) {
    const auto r = numbers<4>(node, "rotation", label);
    const glm::dquat q(r[3], r[0], r[1], r[2]);
    if (!(glm::length(q) > 1e-12)) fail(ErrorCode::kParse, label + ": rotation is zero");
    out.rotation = glm::normalize(q);
  }
  if (node.contains("scale")) {
    const auto s = numbers<3>(node, "scale", label);
    out.scale = {s[0], s[1], s[2]};
  }
  return out;
}

}  // namespace c2g2
