// A CharacterModel on the GPU, drawn with linear blend skinning (internal to
// the renderer; the app uses ViewportRenderer).
#ifndef C2G2_VIEWER_RENDER_CHARACTER_RENDERER_H
#define C2G2_VIEWER_RENDER_CHARACTER_RENDERER_H

#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gl/gl_functions.h"
#include "render/character_model.h"
#include "render/shader_program.h"

namespace c2g2::viewer {

struct SceneLighting {
  glm::vec3 key_direction{0.0f, 1.0f, 0.0f};  // world space, towards the light
  glm::vec3 fill_direction{0.0f, 0.0f, 1.0f};
};

class CharacterRenderer {
 public:
  // Uploads meshes and base-colour textures. Throws std::runtime_error on GL
  // errors or a skin with more joints than a texture can hold.
  explicit CharacterRenderer(std::shared_ptr<const CharacterModel> model);
  ~CharacterRenderer();
  CharacterRenderer(const CharacterRenderer&) = delete;
  CharacterRenderer& operator=(const CharacterRenderer&) = delete;

  const CharacterModel& model() const { return *model_; }

  // Draws every primitive: skinned ones with `joint_matrices` (one per skin
  // joint), rigid ones with their node's matrix from `node_world`. Opaque
  // and masked materials first, then blended ones.
  void draw(const glm::mat4& view_projection, const SceneLighting& lighting,
            const std::vector<glm::mat4>& node_world, const std::vector<glm::mat4>& joint_matrices);

 private:
  struct GpuPrimitive {
    GLuint vertex_array = 0;
    GLuint vertex_buffer = 0;
    GLuint index_buffer = 0;
    GLsizei index_count = 0;
  };

  void draw_primitives(bool blended, const std::vector<glm::mat4>& node_world);

  std::shared_ptr<const CharacterModel> model_;
  ShaderProgram program_;
  std::vector<GpuPrimitive> primitives_;
  std::vector<GLuint> textures_;
  GLuint joint_texture_ = 0;
  GLint max_texture_size_ = 0;
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_CHARACTER_RENDERER_H
