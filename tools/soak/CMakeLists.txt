# c2g2_soak: sessions sharing one model under cancels, through libc2g2.so only.
add_executable(c2g2_soak soak_sessions.cpp)
target_link_libraries(c2g2_soak PRIVATE c2g2_capi Threads::Threads)
set_target_properties(c2g2_soak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(c2g2_soak PRIVATE C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
