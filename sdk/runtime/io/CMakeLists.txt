include(file_io_library.cmake)
target_link_libraries(c2g2_runtime PUBLIC c2g2_file_io)

c2g2_sources(c2g2_runtime
  mapped_file.cpp
  model_pack_manifest.cpp
  safetensors.cpp
)
