#include "render/grid_renderer.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "render/shader_sources.h"

namespace c2g2::viewer {

namespace {

struct LineVertex {
  glm::vec3 position;
  glm::vec4 colour;  // sRGB
};

constexpr glm::vec4 kLineColour{0.30f, 0.31f, 0.34f, 1.0f};
constexpr glm::vec4 kXAxisColour{0.70f, 0.27f, 0.27f, 1.0f};
constexpr glm::vec4 kZAxisColour{0.27f, 0.40f, 0.75f, 1.0f};

// The 1, 2, 5 × 10^k step nearest above `raw`.
float nice_step(float raw) {
  const float power = std::pow(10.0f, std::floor(std::log10(raw)));
  for (float multiple : {1.0f, 2.0f, 5.0f}) {
    if (multiple * power >= raw) return multiple * power;
  }
  return 10.0f * power;
}

}  // namespace

GridLayout grid_layout_for(const Bounds& scene) {
  GridLayout layout;
  if (scene.empty()) return layout;
  const glm::vec3 size = scene.size();
  const float extent = std::max({size.x, size.z, size.y, 0.5f});
  layout.spacing = nice_step(extent / 8.0f);
  layout.half_lines = std::clamp(static_cast<int>(std::ceil(extent / layout.spacing)), 4, 64);
  const glm::vec3 centre = scene.centre();
  layout.centre = glm::vec3(std::round(centre.x / layout.spacing) * layout.spacing, 0.0f,
                            std::round(centre.z / layout.spacing) * layout.spacing);
  return layout;
}

GridRenderer::GridRenderer()
    : program_("grid", shader_sources::kLineVertex, shader_sources::kLineFragment) {
  glGenVertexArrays(1, &vertex_array_);
  glGenBuffers(1, &vertex_buffer_);
  glBindVertexArray(vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                        reinterpret_cast<const void*>(offsetof(LineVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                        reinterpret_cast<const void*>(offsetof(LineVertex, colour)));
  glBindVertexArray(0);
}

GridRenderer::~GridRenderer() {
  glDeleteBuffers(1, &vertex_buffer_);
  glDeleteVertexArrays(1, &vertex_array_);
}

void GridRenderer::rebuild(const GridLayout& layout) {
  std::vector<LineVertex> vertices;
  const float half = layout.spacing * static_cast<float>(layout.half_lines);
  for (int i = -layout.half_lines; i <= layout.half_lines; ++i) {
    const float offset = layout.spacing * static_cast<float>(i);
    const float x = layout.centre.x + offset;
    const float z = layout.centre.z + offset;
    // Lines through the world origin are the axes.
    const bool x_is_axis = std::abs(x) < layout.spacing * 0.01f;
    const bool z_is_axis = std::abs(z) < layout.spacing * 0.01f;
    vertices.push_back({{x, 0.0f, layout.centre.z - half}, x_is_axis ? kZAxisColour : kLineColour});
    vertices.push_back({{x, 0.0f, layout.centre.z + half}, x_is_axis ? kZAxisColour : kLineColour});
    vertices.push_back({{layout.centre.x - half, 0.0f, z}, z_is_axis ? kXAxisColour : kLineColour});
    vertices.push_back({{layout.centre.x + half, 0.0f, z}, z_is_axis ? kXAxisColour : kLineColour});
  }
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(LineVertex)), vertices.data(),
               GL_STATIC_DRAW);
  vertex_count_ = static_cast<GLsizei>(vertices.size());
  built_ = layout;
  has_geometry_ = true;
}

void GridRenderer::draw(const glm::mat4& view_projection, const GridLayout& layout) {
  if (!has_geometry_ || !(built_ == layout)) rebuild(layout);
  program_.use();
  glUniformMatrix4fv(program_.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
  glBindVertexArray(vertex_array_);
  glDrawArrays(GL_LINES, 0, vertex_count_);
  glBindVertexArray(0);
}

}  // namespace c2g2::viewer
