# c2g2-viewer: the interactive timeline tool. It uses the SDK only through its
# public C headers (c2g2::c2g2), so it builds inside the SDK tree
# (C2G2_BUILD_VIEWER) or on its own against an installed SDK:
#   cmake -S viewer -B build-viewer -Dc2g2_DIR=<prefix>/lib/cmake/c2g2
cmake_minimum_required(VERSION 3.18)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(c2g2_viewer LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  find_package(c2g2 0.1 REQUIRED)
  set(C2G2_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../shared/assets" CACHE PATH "Third-party assets read by tests")
  set(C2G2_GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../shared/golden" CACHE PATH "Official reference tensors")
  set(C2G2_VIEWER_STANDALONE ON)
  set(C2G2_VIEWER_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
  option(C2G2_BUILD_TESTS "Build the viewer's tests" ON)
else()
  set(C2G2_VIEWER_ROOT ${PROJECT_SOURCE_DIR})
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(glfw3 3.3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(IMGUI_LIBRARY imgui REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
find_package(glm REQUIRED)

# The glTF character reader is the plugin's c2g2_gltf (torch-free, no SDK
# internals), so the viewer draws the joints the SDK retargets. In the SDK
# tree the plugin has defined it; an installed SDK has only the C ABI, so a
# standalone build compiles it from this source tree (plugin/src/gltf).
if(NOT TARGET c2g2_gltf)
  add_subdirectory(${C2G2_VIEWER_ROOT}/plugin/src/gltf ${CMAKE_CURRENT_BINARY_DIR}/c2g2_gltf)
endif()

# One folder a component: io (file reads and atomic writes), gl (function
# loading), context (GLFW window or OSMesa), render (character, stick figure,
# grid), document (takes, edits, undo, sessions, background generation),
# timeline (the widget), audio (playback), app (panels, scripts, main).
foreach(component io gl context render document timeline audio app)
  add_subdirectory(src/${component})
endforeach()

if(C2G2_BUILD_TESTS)
  enable_testing()
  add_subdirectory(${C2G2_VIEWER_ROOT}/tests/viewer ${CMAKE_CURRENT_BINARY_DIR}/tests)
endif()
