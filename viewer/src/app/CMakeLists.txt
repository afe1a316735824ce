# c2g2_viewer_app: the controller, the ImGui interface, the frame loops
# (window and headless), live mode's playback and the script runner; c2g2-viewer: the executable.
add_library(c2g2_viewer_app STATIC
  take_preview.cpp
  live_playback.cpp
  viewer_controller.cpp
  viewer_ui.cpp
  ui_frames.cpp
  viewer_script_reader.cpp
  viewer_script.cpp)
target_include_directories(c2g2_viewer_app PUBLIC ${C2G2_VIEWER_ROOT}/viewer/src)
target_link_libraries(c2g2_viewer_app
  PUBLIC c2g2_viewer_document c2g2_viewer_render c2g2_viewer_context c2g2_viewer_timeline c2g2_viewer_audio
         c2g2_viewer_imgui_gl
  PRIVATE glfw nlohmann_json::nlohmann_json)
target_compile_options(c2g2_viewer_app PRIVATE -Wall -Wextra)

add_executable(c2g2-viewer main.cpp)
target_link_libraries(c2g2-viewer PRIVATE c2g2_viewer_app CLI11::CLI11)
target_compile_definitions(c2g2-viewer PRIVATE C2G2_DEFAULT_MODEL_DIR="${C2G2_VIEWER_ROOT}/models/default")
set_target_properties(c2g2-viewer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
