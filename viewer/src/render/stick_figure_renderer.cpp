#include "render/stick_figure_renderer.h"

#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl/gl_info.h"
#include "render/shader_sources.h"

namespace c2g2::viewer {

namespace {

constexpr glm::vec3 kBoneColour{0.10f, 0.62f, 0.30f};
constexpr glm::vec3 kJointColour{0.85f, 0.85f, 0.80f};
constexpr float kJointRadiusPerBone = 1.7f;

void add_triangle(std::vector<LitVertex>& out, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                  const glm::vec3& colour) {
  const glm::vec3 cross = glm::cross(b - a, c - a);
  const float length = glm::length(cross);
  if (!(length > 0.0f)) return;
  const glm::vec3 normal = cross / length;
  out.push_back({a, normal, colour});
  out.push_back({b, normal, colour});
  out.push_back({c, normal, colour});
}

// Any unit vector perpendicular to `axis` (a unit vector).
glm::vec3 perpendicular(const glm::vec3& axis) {
  const glm::vec3 helper = std::abs(axis.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
  return glm::normalize(glm::cross(axis, helper));
}

void add_bone(std::vector<LitVertex>& out, const glm::vec3& from, const glm::vec3& to, float radius) {
  const glm::vec3 along = to - from;
  const float length = glm::length(along);
  if (!(length > 1e-6f)) return;
  const glm::vec3 axis = along / length;
  const glm::vec3 u = perpendicular(axis) * radius;
  const glm::vec3 v = glm::cross(axis, u);
  const glm::vec3 corners[4] = {u, v, -u, -v};
  for (int side = 0; side < 4; ++side) {
    const glm::vec3& c0 = corners[side];
    const glm::vec3& c1 = corners[(side + 1) % 4];
    add_triangle(out, from + c0, from + c1, to + c1, kBoneColour);
    add_triangle(out, from + c0, to + c1, to + c0, kBoneColour);
  }
}

void add_joint(std::vector<LitVertex>& out, const glm::vec3& centre, float radius) {
  const glm::vec3 x(radius, 0.0f, 0.0f), y(0.0f, radius, 0.0f), z(0.0f, 0.0f, radius);
  const glm::vec3 ring[4] = {x, z, -x, -z};
  for (int side = 0; side < 4; ++side) {
    const glm::vec3& a = ring[side];
    const glm::vec3& b = ring[(side + 1) % 4];
    add_triangle(out, centre + y, centre + b, centre + a, kJointColour);
    add_triangle(out, centre - y, centre + a, centre + b, kJointColour);
  }
}

}  // namespace

std::vector<LitVertex> stick_figure_triangles(const StickFigureFrame& frame, const StickFigurePlacement& placement,
                                              float bone_radius) {
  std::vector<LitVertex> triangles;
  const std::size_t joints = frame.positions.size();
  for (std::size_t joint = 0; joint < joints; ++joint) {
    const glm::vec3 at = placement.apply(frame.positions[joint]);
    const int parent = joint < frame.parents.size() ? frame.parents[joint] : -1;
    if (parent >= 0 && static_cast<std::size_t>(parent) < joints) {
      add_bone(triangles, placement.apply(frame.positions[parent]), at, bone_radius);
    }
    add_joint(triangles, at, bone_radius * kJointRadiusPerBone);
  }
  return triangles;
}

StickFigureRenderer::StickFigureRenderer()
    : program_("stick figure", shader_sources::kLitVertex, shader_sources::kLitFragment) {
  glGenVertexArrays(1, &vertex_array_);
  glGenBuffers(1, &vertex_buffer_);
  glBindVertexArray(vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  const GLsizei stride = sizeof(LitVertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(LitVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(LitVertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(LitVertex, colour)));
  glBindVertexArray(0);
}

StickFigureRenderer::~StickFigureRenderer() {
  glDeleteBuffers(1, &vertex_buffer_);
  glDeleteVertexArrays(1, &vertex_array_);
}

void StickFigureRenderer::draw(const glm::mat4& view_projection, const SceneLighting& lighting,
                               const StickFigureFrame& frame, const StickFigurePlacement& placement) {
  // Bones as thick as 8% of the figure's trunk (spine to neck).
  const float trunk = frame.positions.size() >= 2 ? glm::length(frame.positions[1] - frame.positions[0]) : 0.0f;
  const float radius = std::max(0.08f * trunk * placement.scale, 1e-4f);
  draw_triangles(view_projection, lighting, stick_figure_triangles(frame, placement, radius));
}

void StickFigureRenderer::draw_triangles(const glm::mat4& view_projection, const SceneLighting& lighting,
                                         const std::vector<LitVertex>& triangles) {
  if (triangles.empty()) return;
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size() * sizeof(LitVertex)), triangles.data(),
               GL_STREAM_DRAW);
  program_.use();
  glUniformMatrix4fv(program_.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform3fv(program_.uniform("u_key_direction"), 1, glm::value_ptr(lighting.key_direction));
  glUniform3fv(program_.uniform("u_fill_direction"), 1, glm::value_ptr(lighting.fill_direction));
  glBindVertexArray(vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size()));
  glBindVertexArray(0);
  throw_on_gl_error("drawing the stick figure");
}

}  // namespace c2g2::viewer
