# The c2g2 command line.
add_executable(c2g2 main.cpp shared_options.cpp generate_command.cpp stream_command.cpp info_command.cpp progress_bar.cpp train_command.cpp corpus_command.cpp eval_command.cpp retarget_command.cpp
                    take_output.cpp batch_manifest.cpp batch_command.cpp)
# train, corpus and eval need the offline library; libc2g2.so never does.
target_link_libraries(c2g2 PRIVATE c2g2_offline c2g2_plugin c2g2_torch CLI11::CLI11)
set_target_properties(c2g2 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(c2g2 PRIVATE C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
