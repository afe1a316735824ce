# c2g2_gltf: reading glTF characters (the container, node transforms and the
# hierarchy, accessors, the meshes a renderer draws) and writing the
# container. The plugin and the viewer both link it, so the viewer draws the
# very joints the SDK retargets. It includes no torch and no offline header
# and links neither c2g2_runtime nor libtorch.
#
# In the SDK tree the plugin adds this folder. A standalone viewer build
# (viewer/CMakeLists.txt) has only the installed C ABI, so it adds this folder
# from the same source tree.
add_library(c2g2_gltf STATIC
  gltf_document.cpp
  node_transform.cpp
  gltf_accessor.cpp
  gltf_hierarchy.cpp
  gltf_meshes.cpp
)
get_filename_component(c2g2_plugin_src_dir ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
target_include_directories(c2g2_gltf PUBLIC ${c2g2_plugin_src_dir})
target_link_libraries(c2g2_gltf PUBLIC nlohmann_json::nlohmann_json glm::glm)
# A standalone viewer build has no SDK tree targets: it builds the SDK's file
# helpers (c2g2_file_io) from the same source tree.
if(NOT TARGET c2g2_file_io)
  include(${CMAKE_CURRENT_SOURCE_DIR}/../../../sdk/runtime/io/file_io_library.cmake)
endif()
target_link_libraries(c2g2_gltf PUBLIC c2g2_file_io)
