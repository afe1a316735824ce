# c2g2_offline: the offline tools' code (training, datasets, the synthetic
# corpus, mocap import, evaluation, metrics). Each folder lists its sources.
add_library(c2g2_offline STATIC)
target_include_directories(c2g2_offline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c2g2_offline PUBLIC c2g2_runtime PRIVATE c2g2_torch_headers)
target_precompile_headers(c2g2_offline PRIVATE <torch/torch.h>)

add_subdirectory(metrics)
add_subdirectory(mocap)
add_subdirectory(dataset)
add_subdirectory(synthetic)
add_subdirectory(training)
add_subdirectory(evaluation)
