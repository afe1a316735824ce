# c2g2_viewer_context: where the OpenGL 3.3 core context comes from (a GLFW
# window, or OSMesa for headless runs).
add_library(c2g2_viewer_context STATIC gl_context.cpp glfw_window_context.cpp osmesa_context.cpp)
target_link_libraries(c2g2_viewer_context PUBLIC c2g2_viewer_gl PRIVATE glfw ${CMAKE_DL_LIBS})
# OSMesa's headers only (constants and types): the library is dlopen()ed at
# run time, so PkgConfig::OSMESA is deliberately not linked.
target_include_directories(c2g2_viewer_context PRIVATE
  $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(c2g2_viewer_context PRIVATE -Wall -Wextra)
