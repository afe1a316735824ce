#include "gltf/gltf_clip.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace c2g2 {
namespace {

// Key interval [k, k+1] and the fraction within it for time t.
void locate(const std::vector<float>& times, double t, size_t& k, double& u) {
  if (t <= times.front() || times.size() == 1) {
    k = 0;
    u = 0;
    return;
  }
  if (t >= times.back()) {
    k = times.size() - 2;
    u = 1;
    return;
  }
  k = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), float(t)) - times.begin()) - 1;
  k = std::min(k, times.size() - 2);
  const double span = double(times[k + 1]) - double(times[k]);
  u = span > 0 ? (t - double(times[k])) / span : 0.0;
}

template <int N>
glm::vec<N, double> key(const ClipChannel& c, size_t k, int part) {
  const int stride = c.interpolation == ClipInterpolation::kCubicSpline ? 3 : 1;
  const float* v = c.values.data() + (k * stride + (stride == 3 ? part : 0)) * N;
  glm::vec<N, double> out;
  for (int i = 0; i < N; ++i) out[i] = v[i];
  return out;
}

template <int N>
glm::vec<N, double> sample_vec(const ClipChannel& c, double t) {
  size_t k;
  double u;
  locate(c.times, t, k, u);
  if (c.times.size() == 1) return key<N>(c, 0, 1);
  if (c.interpolation == ClipInterpolation::kStep) return key<N>(c, u >= 1 ? k + 1 : k, 1);
  if (c.interpolation == ClipInterpolation::kLinear) return key<N>(c, k, 1) * (1 - u) + key<N>(c, k + 1, 1) * u;
  const double dt = double(c.times[k + 1]) - double(c.times[k]);
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * key<N>(c, k, 1) + (u3 - 2 * u2 + u) * dt * key<N>(c, k, 2) +
         (-2 * u3 + 3 * u2) * key<N>(c, k + 1, 1) + (u3 - u2) * dt * key<N>(c, k + 1, 0);
}

glm::dquat to_quat(const glm::dvec4& v) { return glm::normalize(glm::dquat(v.w, v.x, v.y, v.z)); }

}  // namespace

void sample_clip(const GltfClip& clip, double time_s, std::vector<glm::dquat>& rotations,
                 std::vector<glm::dvec3>& translations) {
  const double t = clip.duration > 0 ? std::fmod(time_s, clip.duration) : 0.0;
  for (const ClipChannel& c : clip.channels) {
    if (c.times.empty()) continue;
    const size_t j = static_cast<size_t>(c.joint);
    if (c.path == ClipChannel::Path::kTranslation) {
      translations[j] = sample_vec<3>(c, t);
    } else if (c.interpolation == ClipInterpolation::kLinear && c.times.size() > 1) {
      size_t k;
      double u;
      locate(c.times, t, k, u);
      rotations[j] = glm::normalize(glm::slerp(to_quat(key<4>(c, k, 1)), to_quat(key<4>(c, k + 1, 1)), u));
    } else {
      rotations[j] = to_quat(sample_vec<4>(c, t));
    }
  }
}

const GltfClip& find_clip(const std::vector<GltfClip>& clips, const std::string& name, const std::string& label) {
  std::string known;
  for (const GltfClip& c : clips) {
    if (c.name == name) return c;
    known += (known.empty() ? "" : ", ") + c.name;
  }
  fail(ErrorCode::kInvalidArgument, label + ": no animation named '" + name + "' (the file has: " +
                                        (known.empty() ? std::string("none") : known) + ")");
}

}  // namespace c2g2
