#include "viewer_app_test_support.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "../viewer_test_data.h"

namespace c2g2::viewer::testing {

std::string default_model_dir() { return std::string(C2G2_TEST_SOURCE_DIR) + "/models/default"; }

std::string asset(const std::string& relative) {
  const std::string path = shared_assets_dir() + "/" + relative;
  return std::filesystem::exists(path) ? path : std::string();
}

std::string speech_like_wav(const std::string& dir, double seconds) {
  const std::string path = dir + "/speech.wav";
  write_speech_like_wav(path, seconds);
  return path;
}

std::string fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(C2G2_TEST_BINARY_DIR) / "work" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

ExportedAnimation read_exported_animation(const std::string& glb_path, const std::string& name) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  if (!loader.LoadBinaryFromFile(&model, &error, &warning, glb_path)) {
    ADD_FAILURE() << glb_path << ": " << error;
    return {};
  }
  for (const tinygltf::Animation& animation : model.animations) {
    if (animation.name != name) continue;
    ExportedAnimation out;
    out.name = name;
    for (const tinygltf::AnimationChannel& channel : animation.channels) {
      const tinygltf::AnimationSampler& sampler = animation.samplers[size_t(channel.sampler)];
      const tinygltf::Accessor& accessor = model.accessors[size_t(sampler.output)];
      const tinygltf::BufferView& view = model.bufferViews[size_t(accessor.bufferView)];
      const int components = accessor.type == TINYGLTF_TYPE_VEC4 ? 4 : 3;
      const unsigned char* data = model.buffers[size_t(view.buffer)].data.data() + view.byteOffset + accessor.byteOffset;
      ExportedChannel c{channel.target_node, channel.target_path, components, {}};
      c.values.resize(accessor.count * size_t(components));
      std::memcpy(c.values.data(), data, c.values.size() * sizeof(float));
      out.frames = int64_t(accessor.count);
      out.channels.push_back(std::move(c));
    }
    if (animation.extras.Has("c2g2_markers")) {
      const tinygltf::Value& markers = animation.extras.Get("c2g2_markers");
      for (size_t i = 0; i < markers.ArrayLen(); ++i)
        out.markers.push_back({markers.Get(int(i)).Get("time").GetNumberAsDouble(),
                               markers.Get(int(i)).Get("kind").Get<std::string>()});
    }
    return out;
  }
  ADD_FAILURE() << glb_path << " has no animation named '" << name << "'";
  return {};
}

int run_command(const std::string& command, std::string& output) {
  output.clear();
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace c2g2::viewer::testing
