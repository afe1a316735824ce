#include "gltf/gltf_animation_export.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/error.h"
#include "gltf/node_transform.h"

namespace c2g2 {
namespace {

using ojson = nlohmann::ordered_json;

// Replaces an animated node's matrix by its TRS fields.
void make_trs(ojson& node, const std::string& label) {
  if (!node.contains("matrix")) return;
  const NodeTransform t = node_transform(node, label);
  node.erase("matrix");
  node["translation"] = {t.translation.x, t.translation.y, t.translation.z};
  node["rotation"] = {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w};
  node["scale"] = {t.scale.x, t.scale.y, t.scale.z};
}

void min_max(const std::vector<float>& v, int width, std::vector<float>& lo, std::vector<float>& hi) {
  lo.assign(v.begin(), v.begin() + width);
  hi = lo;
  for (size_t i = 0; i < v.size(); ++i) {
    lo[i % size_t(width)] = std::min(lo[i % size_t(width)], v[i]);
    hi[i % size_t(width)] = std::max(hi[i % size_t(width)], v[i]);
  }
}

}  // namespace

int add_animation(GltfDocument& doc, const CharacterSkeleton& skeleton, const RetargetResult& result,
                  const AnimationExportOptions& options) {
  if (result.joints != skeleton.joint_count() || result.frames < 1)
    fail(ErrorCode::kInvalidArgument, "retargeted motion does not fit the skeleton it is exported with");
  std::vector<float> times;
  for (int64_t f = 0; f < result.frames; ++f) times.push_back(float(double(f) / result.fps));
  const int time_accessor = doc.add_float_accessor(times, "SCALAR", result.frames, {times.front()}, {times.back()});

  ojson animation{{"name", options.name}, {"channels", ojson::array()}, {"samplers", ojson::array()}};
  auto add_channel = [&](int joint, const char* path, std::vector<float> values, const char* type, int width) {
    const int node = skeleton.joints[size_t(joint)].node;
    if (node < 0 || !doc.json.contains("nodes") || size_t(node) >= doc.json["nodes"].size())
      fail(ErrorCode::kInvalidArgument, "joint '" + skeleton.joints[size_t(joint)].name + "' has no glTF node");
    make_trs(doc.json["nodes"][size_t(node)], "node " + std::to_string(node));
    std::vector<float> lo, hi;
    min_max(values, width, lo, hi);
    const int accessor = doc.add_float_accessor(values, type, result.frames, lo, hi);
    animation["samplers"].push_back({{"input", time_accessor}, {"interpolation", "LINEAR"}, {"output", accessor}});
    animation["channels"].push_back({{"sampler", animation["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  };
  for (int j = 0; j < result.joints; ++j) {
    if (result.rotation_animated[size_t(j)]) {
      std::vector<float> q;
      for (int64_t f = 0; f < result.frames; ++f) {
        // Normalised again in float, so every key is unit length as stored.
        const glm::dquat r = glm::normalize(result.rotation(f, j));
        glm::vec4 v(float(r.x), float(r.y), float(r.z), float(r.w));
        v /= std::sqrt(glm::dot(v, v));
        q.insert(q.end(), {v.x, v.y, v.z, v.w});
      }
      add_channel(j, "rotation", std::move(q), "VEC4", 4);
    }
    if (result.translation_animated[size_t(j)]) {
      std::vector<float> t;
      for (int64_t f = 0; f < result.frames; ++f) {
        const glm::dvec3& v = result.translation(f, j);
        t.insert(t.end(), {float(v.x), float(v.y), float(v.z)});
      }
      add_channel(j, "translation", std::move(t), "VEC3", 3);
    }
  }
  if (animation["channels"].empty()) fail(ErrorCode::kInvalidArgument, "nothing to export: no joint is animated (check the mask and the map)");
  if (!options.markers.empty()) {
    ojson markers = ojson::array();
    for (const TimelineMarker& m : options.markers) {
      ojson item{{"time", m.time_s}, {"kind", m.kind}};
      if (!m.label.empty()) item["label"] = m.label;
      markers.push_back(std::move(item));
    }
    animation["extras"] = {{"c2g2_markers", std::move(markers)}};
  }
  return doc.append("animations", std::move(animation));
}

void sort_markers_by_time(std::vector<TimelineMarker>& markers) {
  std::stable_sort(markers.begin(), markers.end(),
                   [](const TimelineMarker& x, const TimelineMarker& y) { return x.time_s < y.time_s; });
}

}  // namespace c2g2
