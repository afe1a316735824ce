# c2g2_runtime: everything a game process runs. Each folder lists its sources.
add_library(c2g2_runtime STATIC)
target_include_directories(c2g2_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/sdk/include)
target_link_libraries(c2g2_runtime PUBLIC nlohmann_json::nlohmann_json glm::glm Threads::Threads PRIVATE c2g2_torch_headers)
target_precompile_headers(c2g2_runtime PRIVATE <torch/torch.h>)

# The runtime and the plugin never include offline headers.
file(GLOB c2g2_offline_folders LIST_DIRECTORIES true RELATIVE ${PROJECT_SOURCE_DIR}/sdk/offline
     ${PROJECT_SOURCE_DIR}/sdk/offline/*)
list(FILTER c2g2_offline_folders EXCLUDE REGEX "\\.")
file(GLOB_RECURSE c2g2_runtime_files CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${PROJECT_SOURCE_DIR}/sdk/include/*.h ${PROJECT_SOURCE_DIR}/sdk/include/*.hpp
     ${PROJECT_SOURCE_DIR}/plugin/src/*.h ${PROJECT_SOURCE_DIR}/plugin/src/*.cpp
     ${PROJECT_SOURCE_DIR}/plugin/include/*.h)
set(c2g2_include_stamp ${CMAKE_CURRENT_BINARY_DIR}/runtime_includes.checked)
# The script takes its lists comma-separated (a ";" would split the command).
string(REPLACE ";" "," c2g2_folders_arg "${c2g2_offline_folders}")
set(c2g2_roots_arg
    "${CMAKE_CURRENT_SOURCE_DIR},${PROJECT_SOURCE_DIR}/sdk/include,${PROJECT_SOURCE_DIR}/plugin/src,${PROJECT_SOURCE_DIR}/plugin/include")
add_custom_command(OUTPUT ${c2g2_include_stamp}
  COMMAND ${CMAKE_COMMAND} -DFOLDERS=${c2g2_folders_arg} -DROOTS=${c2g2_roots_arg}
          -DSTAMP=${c2g2_include_stamp} -P ${PROJECT_SOURCE_DIR}/cmake/CheckRuntimeIncludes.cmake
  DEPENDS ${c2g2_runtime_files} ${PROJECT_SOURCE_DIR}/cmake/CheckRuntimeIncludes.cmake
  COMMENT "Checking that the runtime and the plugin include no offline header" VERBATIM)
add_custom_target(c2g2_runtime_include_check DEPENDS ${c2g2_include_stamp})
add_dependencies(c2g2_runtime c2g2_runtime_include_check)
set(C2G2_OFFLINE_FOLDERS "${c2g2_folders_arg}" CACHE INTERNAL "sdk/offline's folders, for the include check")

add_subdirectory(io)
add_subdirectory(audio)
add_subdirectory(motion)
add_subdirectory(model)
add_subdirectory(sampler)
add_subdirectory(engine)
add_subdirectory(stream)
add_subdirectory(capi)
