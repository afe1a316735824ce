# engine_host: a C program that loads libc2g2.so with dlopen and drives a whole
# take, the way an engine plugin does. Only the headers are used at build
# time; tests/capi/test_engine_host.cpp runs it.
add_executable(engine_host engine_host.c)
set_target_properties(engine_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_definitions(engine_host PRIVATE _POSIX_C_SOURCE=200809L)
target_compile_options(engine_host PRIVATE -Wall -Wextra)
target_include_directories(engine_host PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(engine_host PRIVATE ${CMAKE_DL_LIBS} m)
add_dependencies(engine_host c2g2_capi)

# engine_host_cpp: the same take through the header-only C++ wrapper
# (c2g2/c2g2_plugin.hpp), linked against libc2g2.so like any application;
# tests/capi/test_engine_host_cpp.cpp runs it on the shipped model.
add_executable(engine_host_cpp engine_host.cpp)
target_compile_features(engine_host_cpp PRIVATE cxx_std_17)
target_compile_options(engine_host_cpp PRIVATE -Wall -Wextra)
target_link_libraries(engine_host_cpp PRIVATE c2g2_capi)

# engine_host_stream: a talking character in a 60 Hz game loop with a live
# stream (audio thread, game thread, the stream's worker), through dlopen;
# tests/capi/test_engine_host.cpp runs it.
find_package(Threads REQUIRED)
add_executable(engine_host_stream engine_host_stream.c)
set_target_properties(engine_host_stream PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_definitions(engine_host_stream PRIVATE _POSIX_C_SOURCE=200809L)
target_compile_options(engine_host_stream PRIVATE -Wall -Wextra)
target_include_directories(engine_host_stream PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(engine_host_stream PRIVATE ${CMAKE_DL_LIBS} Threads::Threads m)
add_dependencies(engine_host_stream c2g2_capi)
