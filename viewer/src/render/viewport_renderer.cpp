#include "render/viewport_renderer.h"

#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "gl/gl_functions.h"
#include "gl/gl_info.h"
#include "render/body_capsule_outline.h"
#include "render/character_pose.h"
#include "render/character_renderer.h"
#include "render/grid_renderer.h"
#include "render/stick_figure_renderer.h"

namespace c2g2::viewer {

struct ViewportRenderer::Resources {
  GridRenderer grid;
  StickFigureRenderer stick_figure;
  std::unique_ptr<CharacterRenderer> character;
  PoseBinding binding;
  std::vector<BodyCapsuleShape> capsules;
  std::vector<glm::mat4> rest_world;  // the character's nodes in the rest pose
};

namespace {

bool shows_character(ViewportLayout layout) { return layout != ViewportLayout::kStickFigure; }
bool shows_stick_figure(ViewportLayout layout) { return layout != ViewportLayout::kCharacter; }

// Lights fixed to the camera (key from the upper left, fill from the right),
// so a character is lit the same from every side it is viewed.
SceneLighting camera_lighting(const glm::mat4& view) {
  const glm::mat3 camera_to_world = glm::transpose(glm::mat3(view));
  SceneLighting lighting;
  lighting.key_direction = glm::normalize(camera_to_world * glm::vec3(-0.45f, 0.65f, 0.60f));
  lighting.fill_direction = glm::normalize(camera_to_world * glm::vec3(0.70f, 0.05f, 0.70f));
  return lighting;
}

}  // namespace

ViewportRenderer::ViewportRenderer() {
  if (!gl_functions_loaded()) throw std::runtime_error("ViewportRenderer: no OpenGL context is active");
  resources_ = std::make_unique<Resources>();
  throw_on_gl_error("creating the viewport renderer");
}

ViewportRenderer::~ViewportRenderer() = default;

void ViewportRenderer::set_character(std::shared_ptr<const CharacterModel> model,
                                     const std::vector<std::string>& joint_names,
                                     const std::vector<c2g2_body_capsule>& capsules) {
  if (!model) throw std::runtime_error("ViewportRenderer::set_character: no model (use clear_character)");
  PoseBinding binding(*model, joint_names);
  std::vector<BodyCapsuleShape> shapes;
  for (const c2g2_body_capsule& c : capsules) {
    if (c.joint < 0 || static_cast<std::size_t>(c.joint) >= binding.joint_count())
      throw std::runtime_error("ViewportRenderer::set_character: a body capsule names joint " + std::to_string(c.joint) +
                               " of " + std::to_string(binding.joint_count()));
    shapes.push_back({binding.node_of_joint(static_cast<std::size_t>(c.joint)), glm::vec3(c.ax, c.ay, c.az),
                      glm::vec3(c.bx, c.by, c.bz), c.radius});
  }
  std::vector<glm::mat4> rest_world = rest_node_world_matrices(*model);
  auto renderer = std::make_unique<CharacterRenderer>(std::move(model));
  resources_->binding = std::move(binding);
  resources_->character = std::move(renderer);
  resources_->capsules = std::move(shapes);
  resources_->rest_world = std::move(rest_world);
}

void ViewportRenderer::clear_character() {
  resources_->character.reset();
  resources_->binding = PoseBinding();
  resources_->capsules.clear();
  resources_->rest_world.clear();
}

const CharacterModel* ViewportRenderer::character() const {
  return resources_->character ? &resources_->character->model() : nullptr;
}

StickFigurePlacement ViewportRenderer::stick_figure_placement(const ViewportScene& scene) const {
  const Bounds body = character() ? character()->rest_bounds() : Bounds();
  return place_stick_figure(scene.stick_figure, body,
                            scene.layout == ViewportLayout::kSideBySide ? StickFigureSite::kBeside : StickFigureSite::kOver);
}

Bounds ViewportRenderer::scene_bounds(const ViewportScene& scene) const {
  Bounds bounds;
  if (shows_character(scene.layout) && character()) bounds.extend(character()->rest_bounds());
  if (shows_stick_figure(scene.layout) && !scene.stick_figure.empty()) {
    bounds.extend(placed_bounds(scene.stick_figure, stick_figure_placement(scene)));
  }
  return bounds;
}

void ViewportRenderer::render(const ViewportScene& scene, RenderTarget& target) {
  // The caller's framebuffer and viewport come back afterwards (the UI draws
  // to the window right after).
  GLint previous_framebuffer = 0;
  GLint previous_viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_framebuffer);
  glGetIntegerv(GL_VIEWPORT, previous_viewport);
  target.bind();
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);

  const glm::mat4 view = scene.camera.view();
  const glm::mat4 view_projection = scene.camera.projection(target.aspect()) * view;
  const SceneLighting lighting = camera_lighting(view);

  if (scene.show_grid) resources_->grid.draw(view_projection, grid_layout_for(scene_bounds(scene)));

  CharacterRenderer* character = resources_->character.get();
  if (shows_character(scene.layout) && character) {
    const CharacterModel& model = character->model();
    const std::vector<glm::mat4> node_world = posed_node_world_matrices(model, resources_->binding, scene.character_pose);
    character->draw(view_projection, lighting, node_world, skin_joint_matrices(model, node_world));
    if (scene.show_body_capsules && !resources_->capsules.empty()) {
      // Outlines in front of the mesh, a few millimetres thick on a person.
      glClear(GL_DEPTH_BUFFER_BIT);
      const StickFigureFrame outlines = body_capsule_outlines(resources_->capsules, resources_->rest_world, node_world);
      const float thickness = 0.004f * std::max(character->model().rest_bounds().size().y, 1e-3f);
      resources_->stick_figure.draw_triangles(view_projection, lighting,
                                              stick_figure_triangles(outlines, StickFigurePlacement{}, thickness));
    }
  }
  if (shows_stick_figure(scene.layout) && !scene.stick_figure.empty()) {
    // Over the character the figure is drawn in front of it, like an x-ray.
    if (scene.layout == ViewportLayout::kOverlaid) glClear(GL_DEPTH_BUFFER_BIT);
    resources_->stick_figure.draw(view_projection, lighting, scene.stick_figure, stick_figure_placement(scene));
  }
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previous_framebuffer));
  glViewport(previous_viewport[0], previous_viewport[1], previous_viewport[2], previous_viewport[3]);
  throw_on_gl_error("rendering the viewport");
}

}  // namespace c2g2::viewer
