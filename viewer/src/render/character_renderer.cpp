#include "render/character_renderer.h"

#include <cstddef>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "gl/gl_info.h"
#include "render/shader_sources.h"

namespace c2g2::viewer {

namespace {

constexpr GLint kBaseColourUnit = 0;
constexpr GLint kJointMatrixUnit = 1;

GLuint upload_texture(const CharacterTexture& texture) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  GLint previous_alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &previous_alignment);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Base colour is sRGB-encoded: the GPU decodes it to linear when sampling.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, texture.image.width, texture.image.height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, texture.image.pixels.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, previous_alignment);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, texture.wrap_s);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, texture.wrap_t);
  glBindTexture(GL_TEXTURE_2D, 0);
  return name;
}

}  // namespace

CharacterRenderer::CharacterRenderer(std::shared_ptr<const CharacterModel> model)
    : model_(std::move(model)),
      program_("character", shader_sources::kCharacterVertex, shader_sources::kCharacterFragment) {
  if (!model_) throw std::runtime_error("CharacterRenderer: no model");
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture_size_);
  if (model_->skin().joint_nodes.size() > static_cast<std::size_t>(max_texture_size_)) {
    throw std::runtime_error(model_->label() + ": " + std::to_string(model_->skin().joint_nodes.size()) +
                             " skin joints are more than this GPU's " + std::to_string(max_texture_size_));
  }
  for (const GltfPrimitive& primitive : model_->primitives()) {
    GpuPrimitive gpu;
    glGenVertexArrays(1, &gpu.vertex_array);
    glGenBuffers(1, &gpu.vertex_buffer);
    glGenBuffers(1, &gpu.index_buffer);
    glBindVertexArray(gpu.vertex_array);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(primitive.vertices.size() * sizeof(GltfVertex)),
                 primitive.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.index_buffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(primitive.indices.size() * sizeof(std::uint32_t)),
                 primitive.indices.data(), GL_STATIC_DRAW);
    const GLsizei stride = sizeof(GltfVertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(GltfVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(GltfVertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(GltfVertex, uv)));
    glEnableVertexAttribArray(3);
    glVertexAttribIPointer(3, 4, GL_UNSIGNED_SHORT, stride, reinterpret_cast<const void*>(offsetof(GltfVertex, joints)));
    glEnableVertexAttribArray(4);
    glVertexAttribPointer(4, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(GltfVertex, weights)));
    glBindVertexArray(0);
    gpu.index_count = static_cast<GLsizei>(primitive.indices.size());
    primitives_.push_back(gpu);
  }
  for (const CharacterTexture& texture : model_->textures()) textures_.push_back(upload_texture(texture));
  glGenTextures(1, &joint_texture_);
  glBindTexture(GL_TEXTURE_2D, joint_texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  throw_on_gl_error(("uploading " + model_->label()).c_str());
}

CharacterRenderer::~CharacterRenderer() {
  for (GpuPrimitive& gpu : primitives_) {
    glDeleteBuffers(1, &gpu.index_buffer);
    glDeleteBuffers(1, &gpu.vertex_buffer);
    glDeleteVertexArrays(1, &gpu.vertex_array);
  }
  if (!textures_.empty()) glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
  glDeleteTextures(1, &joint_texture_);
}

void CharacterRenderer::draw(const glm::mat4& view_projection, const SceneLighting& lighting,
                             const std::vector<glm::mat4>& node_world, const std::vector<glm::mat4>& joint_matrices) {
  if (joint_matrices.size() != model_->skin().joint_nodes.size() || node_world.size() != model_->nodes().size()) {
    throw std::runtime_error(model_->label() + ": drawing needs " + std::to_string(model_->skin().joint_nodes.size()) +
                             " joint matrices and " + std::to_string(model_->nodes().size()) + " node matrices");
  }
  // One row of four RGBA32F texels (the matrix's columns) per joint.
  glActiveTexture(GL_TEXTURE0 + kJointMatrixUnit);
  glBindTexture(GL_TEXTURE_2D, joint_texture_);
  if (!joint_matrices.empty()) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 4, static_cast<GLsizei>(joint_matrices.size()), 0, GL_RGBA, GL_FLOAT,
                 joint_matrices.data());
  }
  program_.use();
  glUniformMatrix4fv(program_.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform3fv(program_.uniform("u_key_direction"), 1, glm::value_ptr(lighting.key_direction));
  glUniform3fv(program_.uniform("u_fill_direction"), 1, glm::value_ptr(lighting.fill_direction));
  glUniform1i(program_.uniform("u_joint_matrices"), kJointMatrixUnit);
  glUniform1i(program_.uniform("u_base_colour_texture"), kBaseColourUnit);

  draw_primitives(false, node_world);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  draw_primitives(true, node_world);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);

  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE0 + kJointMatrixUnit);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0 + kBaseColourUnit);
  glBindTexture(GL_TEXTURE_2D, 0);
  throw_on_gl_error(("drawing " + model_->label()).c_str());
}

void CharacterRenderer::draw_primitives(bool blended, const std::vector<glm::mat4>& node_world) {
  const std::vector<GltfPrimitive>& primitives = model_->primitives();
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const GltfPrimitive& primitive = primitives[i];
    const GltfMaterial& material = model_->material_of(primitive);
    if ((material.alpha_mode == GltfAlphaMode::kBlend) != blended) continue;
    if (material.double_sided) glDisable(GL_CULL_FACE);
    else glEnable(GL_CULL_FACE);
    glUniform1i(program_.uniform("u_skinned"), primitive.skinned ? 1 : 0);
    const glm::mat4 model = primitive.skinned ? glm::mat4(1.0f) : node_world[primitive.node];
    glUniformMatrix4fv(program_.uniform("u_model"), 1, GL_FALSE, glm::value_ptr(model));
    glUniform4fv(program_.uniform("u_base_colour"), 1, glm::value_ptr(material.base_colour_factor));
    glUniform1f(program_.uniform("u_alpha_cutoff"), material.alpha_mode == GltfAlphaMode::kMask ? material.alpha_cutoff : -1.0f);
    const bool textured = material.base_colour_texture >= 0;
    glUniform1i(program_.uniform("u_has_texture"), textured ? 1 : 0);
    glActiveTexture(GL_TEXTURE0 + kBaseColourUnit);
    glBindTexture(GL_TEXTURE_2D, textured ? textures_[material.base_colour_texture] : 0);
    glBindVertexArray(primitives_[i].vertex_array);
    glDrawElements(GL_TRIANGLES, primitives_[i].index_count, GL_UNSIGNED_INT, nullptr);
  }
  glDisable(GL_CULL_FACE);
}

}  // namespace c2g2::viewer
