// The ground grid on y = 0 under the scene, with the x (red) and z (blue)
// axes marked (internal to the renderer).
#ifndef C2G2_VIEWER_RENDER_GRID_RENDERER_H
#define C2G2_VIEWER_RENDER_GRID_RENDERER_H

#include <glm/mat4x4.hpp>

#include "gl/gl_functions.h"
#include "render/bounds.h"
#include "render/shader_program.h"

namespace c2g2::viewer {

struct GridLayout {
  float spacing = 0.25f;    // between lines, world units
  int half_lines = 8;       // lines on each side of the centre
  glm::vec3 centre{0.0f};   // on y = 0, a multiple of spacing

  bool operator==(const GridLayout& other) const {
    return spacing == other.spacing && half_lines == other.half_lines && centre == other.centre;
  }
};

// A grid about twice as wide as `scene`, with a 1-2-5 line spacing.
GridLayout grid_layout_for(const Bounds& scene);

class GridRenderer {
 public:
  GridRenderer();
  ~GridRenderer();
  GridRenderer(const GridRenderer&) = delete;
  GridRenderer& operator=(const GridRenderer&) = delete;

  void draw(const glm::mat4& view_projection, const GridLayout& layout);

 private:
  void rebuild(const GridLayout& layout);

  ShaderProgram program_;
  GLuint vertex_array_ = 0;
  GLuint vertex_buffer_ = 0;
  GLsizei vertex_count_ = 0;
  GridLayout built_;
  bool has_geometry_ = false;
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_GRID_RENDERER_H
