# c2g2_viewer_timeline: the timeline widget (Dear ImGui 1.86 draw lists, no
# GL) and its pure parts: view math, ruler ticks, hit tests, the waveform
# pyramid and onset markers.
# Debian's libimgui.a takes its font rasteriser and rectangle packer
# (stbtt_*, stbrp_*) from libstb.
find_library(C2G2_VIEWER_STB_LIBRARY stb REQUIRED)
add_library(c2g2_viewer_timeline STATIC
  timeline_view.cpp
  ruler_ticks.cpp
  timeline_hit_test.cpp
  timeline_scrollbar.cpp
  waveform_summary.cpp
  onset_markers.cpp
  timeline_painter.cpp
  timeline_widget.cpp)
target_include_directories(c2g2_viewer_timeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${IMGUI_INCLUDE_DIR})
target_link_libraries(c2g2_viewer_timeline PUBLIC c2g2::c2g2 ${IMGUI_LIBRARY} ${C2G2_VIEWER_STB_LIBRARY})
target_compile_options(c2g2_viewer_timeline PRIVATE -Wall -Wextra -Wpedantic)
