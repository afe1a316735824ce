// The TED stick figure as lit 3-D geometry: a square beam per bone and a
// small diamond per joint, rebuilt each frame (internal to the renderer).
#ifndef C2G2_VIEWER_RENDER_STICK_FIGURE_RENDERER_H
#define C2G2_VIEWER_RENDER_STICK_FIGURE_RENDERER_H

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gl/gl_functions.h"
#include "render/character_renderer.h"
#include "render/shader_program.h"
#include "render/stick_figure.h"

namespace c2g2::viewer {

struct LitVertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec3 colour;  // linear
};

// Triangles of the placed figure: bones `bone_radius` thick (world units).
std::vector<LitVertex> stick_figure_triangles(const StickFigureFrame& frame, const StickFigurePlacement& placement,
                                              float bone_radius);

class StickFigureRenderer {
 public:
  StickFigureRenderer();
  ~StickFigureRenderer();
  StickFigureRenderer(const StickFigureRenderer&) = delete;
  StickFigureRenderer& operator=(const StickFigureRenderer&) = delete;

  void draw(const glm::mat4& view_projection, const SceneLighting& lighting, const StickFigureFrame& frame,
            const StickFigurePlacement& placement);
  // Any figure's triangles (stick_figure_triangles), e.g. outlines.
  void draw_triangles(const glm::mat4& view_projection, const SceneLighting& lighting,
                      const std::vector<LitVertex>& triangles);

 private:
  ShaderProgram program_;
  GLuint vertex_array_ = 0;
  GLuint vertex_buffer_ = 0;
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_STICK_FIGURE_RENDERER_H
