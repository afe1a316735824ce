# The whole-file helpers need no torch, so they are a library of their own:
# torch-free code links them without the runtime (plugin/src/gltf's c2g2_gltf,
# which the viewer links too).
add_library(c2g2_file_io STATIC atomic_file.cpp output_location.cpp)
target_include_directories(c2g2_file_io PUBLIC ${PROJECT_SOURCE_DIR}/sdk/runtime)
target_link_libraries(c2g2_runtime PUBLIC c2g2_file_io)

c2g2_sources(c2g2_runtime
  model_pack_manifest.cpp
  safetensors.cpp
)
