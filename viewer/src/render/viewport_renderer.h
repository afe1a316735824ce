// The viewport's one entry point: draws a ViewportScene (character, stick
// figure, grid) into a RenderTarget. Owns the GPU resources; needs the GL
// context it was made on to be current for every call.
#ifndef C2G2_VIEWER_RENDER_VIEWPORT_RENDERER_H
#define C2G2_VIEWER_RENDER_VIEWPORT_RENDERER_H

#include <memory>
#include <string>
#include <vector>

#include <c2g2/c2g2_plugin.h>

#include "render/bounds.h"
#include "render/character_model.h"
#include "render/render_target.h"
#include "render/stick_figure.h"
#include "render/viewport_scene.h"

namespace c2g2::viewer {

class ViewportRenderer {
 public:
  // Compiles the shaders. Needs a current context with loaded GL functions
  // (activate_gl_context); throws std::runtime_error otherwise.
  ViewportRenderer();
  ~ViewportRenderer();
  ViewportRenderer(const ViewportRenderer&) = delete;
  ViewportRenderer& operator=(const ViewportRenderer&) = delete;

  // The character to draw, uploaded to the GPU. `joint_names` are the c2g2
  // character's joints (character_joint_names), the order of every
  // ViewportScene::character_pose; each must name a node of `model`
  // (std::runtime_error names the first that does not).
  // `capsules`: the body's capsules (c2g2_character_body_capsules) to draw
  // when a scene asks for them.
  void set_character(std::shared_ptr<const CharacterModel> model, const std::vector<std::string>& joint_names,
                     const std::vector<c2g2_body_capsule>& capsules = {});
  void clear_character();
  // nullptr when there is none.
  const CharacterModel* character() const;

  // Where the stick figure of `scene` stands (see place_stick_figure).
  StickFigurePlacement stick_figure_placement(const ViewportScene& scene) const;
  // What `scene` shows, for OrbitCamera::frame.
  Bounds scene_bounds(const ViewportScene& scene) const;

  // Clears `target` to the background and draws the scene; the caller's
  // framebuffer binding and viewport are restored afterwards. Throws
  // std::runtime_error for a pose that does not fit the character or a GL
  // error (naming the step).
  void render(const ViewportScene& scene, RenderTarget& target);

 private:
  struct Resources;
  std::unique_ptr<Resources> resources_;
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_VIEWPORT_RENDERER_H
