# c2g2_core: everything that needs no libtorch (file formats, audio, motion).
# c2g2_engine: the models and samplers; the only target that includes torch
# headers, which it keeps private behind torch-free interfaces.
# Each folder under src/ lists its own sources.

add_library(c2g2_core STATIC)
target_include_directories(c2g2_core PUBLIC src include)
target_link_libraries(c2g2_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads)

add_library(c2g2_engine STATIC)
target_include_directories(c2g2_engine PUBLIC src include)
target_link_libraries(c2g2_engine PUBLIC c2g2_core PRIVATE c2g2_torch)
target_precompile_headers(c2g2_engine PRIVATE <torch/torch.h>)

add_subdirectory(src/io)
add_subdirectory(src/audio)
add_subdirectory(src/motion)
add_subdirectory(src/metrics)
add_subdirectory(src/mocap)
add_subdirectory(src/dataset)
add_subdirectory(src/model)
add_subdirectory(src/sampler)
add_subdirectory(src/training)
add_subdirectory(src/evaluation)
add_subdirectory(src/engine)
add_subdirectory(src/synthetic)
add_subdirectory(src/capi)
