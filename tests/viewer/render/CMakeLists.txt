# Render tests: the golden-image comparator, GL loader, PNG files, camera,
# stick figure and character loading (no GL), then headless renders on
# OSMesa compared with the goldens in golden/ (README.md: regenerating).

# The comparator, reusable by other viewer tests (screenshots of the app).
add_library(c2g2_viewer_golden_image STATIC golden_image.cpp)
target_include_directories(c2g2_viewer_golden_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c2g2_viewer_golden_image PUBLIC c2g2_viewer_render PRIVATE nlohmann_json::nlohmann_json)

c2g2_viewer_add_test(viewer_render_golden_image_test SOURCES test_golden_image.cpp
  LABELS render LIBS c2g2_viewer_golden_image)
c2g2_viewer_add_test(viewer_render_gl_loader_test SOURCES test_gl_loader.cpp
  LABELS render LIBS c2g2_viewer_gl)
c2g2_viewer_add_test(viewer_render_png_file_test SOURCES test_png_file.cpp
  LABELS render LIBS c2g2_viewer_render)
c2g2_viewer_add_test(viewer_render_orbit_camera_test SOURCES test_orbit_camera.cpp
  LABELS render LIBS c2g2_viewer_render)
c2g2_viewer_add_test(viewer_render_stick_figure_test SOURCES test_stick_figure.cpp test_scenes.cpp
  LABELS render LIBS c2g2_viewer_render)
c2g2_viewer_add_test(viewer_render_character_model_test SOURCES test_character_model.cpp test_scenes.cpp
  LABELS render LIBS c2g2_viewer_render)
c2g2_viewer_add_test(viewer_render_osmesa_test SOURCES test_osmesa_context.cpp
  LABELS render LIBS c2g2_viewer_context c2g2_viewer_render)
c2g2_viewer_add_test(viewer_render_viewport_golden_test SOURCES test_viewport_golden.cpp test_scenes.cpp
  LABELS render LIBS c2g2_viewer_context c2g2_viewer_golden_image)
c2g2_viewer_add_test(viewer_render_imgui_headless_test SOURCES test_imgui_headless.cpp
  LABELS render LIBS c2g2_viewer_context c2g2_viewer_golden_image c2g2_viewer_imgui_gl)
c2g2_viewer_add_test(viewer_render_textured_character_test SOURCES test_textured_character.cpp test_scenes.cpp
  LABELS render assets LIBS c2g2_viewer_context c2g2_viewer_golden_image)
c2g2_viewer_add_test(viewer_render_glfw_window_test SOURCES test_glfw_window.cpp test_scenes.cpp
  LABELS render LIBS c2g2_viewer_context c2g2_viewer_render c2g2_viewer_imgui_gl
  ENVIRONMENT "${c2g2_window_test_environment}")
