# c2g2_viewer_render: the viewport renderer (skinned character, TED stick
# figure, grid) drawing into FBOs, plus PNG read-back. OpenGL through
# c2g2_viewer_gl only; the SDK through its public C headers only, characters
# read with the plugin's torch-free glTF reader (c2g2_gltf).
find_library(STB_LIBRARY stb REQUIRED)

add_library(c2g2_viewer_render STATIC
  bounds.cpp
  character_model.cpp
  character_pose.cpp
  character_renderer.cpp
  grid_renderer.cpp
  orbit_camera.cpp
  png_file.cpp
  render_target.cpp
  rgba_image.cpp
  sdk_sources.cpp
  shader_program.cpp
  shader_sources.cpp
  stick_figure.cpp
  body_capsule_outline.cpp
  stick_figure_renderer.cpp
  viewport_renderer.cpp)
target_link_libraries(c2g2_viewer_render
  PUBLIC c2g2_viewer_gl c2g2_viewer_io c2g2::c2g2 c2g2_gltf glm::glm
  PRIVATE ${STB_LIBRARY} nlohmann_json::nlohmann_json)
target_include_directories(c2g2_viewer_render PRIVATE ${STB_INCLUDE_DIR})
target_compile_options(c2g2_viewer_render PRIVATE -Wall -Wextra)
