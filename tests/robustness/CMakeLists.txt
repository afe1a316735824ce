# The bad-input suite: for each kind of input the SDK reads (model packs,
# motion, characters, audio, maps, profiles, pins, sessions, recipes,
# datasets, mocap), the classes of hostile input (empty, truncated, wrong
# type, NaN/Inf, absurd sizes, deep nesting, directories for files, missing
# files, unwritable outputs), each asserting a refusal, a message naming the
# file and the problem, no output file created and existing outputs left as
# they were. Label: robustness (plus unit or tool).
add_library(c2g2_robustness_support STATIC file_state.cpp)
target_include_directories(c2g2_robustness_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c2g2_robustness_support PUBLIC GTest::gtest)

c2g2_add_test(test_json_nesting SOURCES test_json_nesting.cpp OFFLINE TORCH LABELS robustness unit
              LIBS c2g2_robustness_support c2g2_plugin c2g2_capi)
c2g2_add_test(test_input_sizes SOURCES test_input_sizes.cpp LABELS robustness unit LIBS c2g2_capi)

if(TARGET c2g2_plugin_test_support)
  # Outputs all or nothing, output locations checked before the work, a full
  # disk (through the c2g2 command line).
  c2g2_add_test(test_outputs SOURCES test_outputs.cpp LABELS robustness tool TEST_LABELS "BeforeTheWork" slow
                LIBS c2g2_robustness_support c2g2_plugin_test_support)
  # glTF URIs inside the character's folder, viewer scripts writing under --out.
  c2g2_add_test(test_paths SOURCES test_paths.cpp LABELS robustness unit TEST_LABELS "CommandLine|ViewerScript" tool "CommandLine|ViewerScript" slow
                LIBS c2g2_robustness_support c2g2_plugin_test_support)
  foreach(test test_outputs test_paths)
    target_include_directories(${test} PRIVATE ${PROJECT_SOURCE_DIR}/tests/plugin)
    target_compile_definitions(${test} PRIVATE C2G2_CLI_PATH="$<TARGET_FILE:c2g2>")
    add_dependencies(${test} c2g2)
  endforeach()
  if(TARGET c2g2-viewer)
    target_compile_definitions(test_paths PRIVATE C2G2_VIEWER_EXE="$<TARGET_FILE:c2g2-viewer>")
    add_dependencies(test_paths c2g2-viewer)
  endif()
endif()

# A disk that fills during training (through c2g2 train).
c2g2_add_test(test_checkpoint_full_disk SOURCES test_checkpoint_full_disk.cpp OFFLINE LABELS robustness tool slow
              LIBS c2g2_robustness_support c2g2_test_training)
target_compile_definitions(test_checkpoint_full_disk PRIVATE C2G2_CLI_PATH="$<TARGET_FILE:c2g2>")
add_dependencies(test_checkpoint_full_disk c2g2)
c2g2_add_test(test_fuzz_regressions SOURCES test_fuzz_regressions.cpp OFFLINE
              LIBS c2g2_plugin LABELS robustness unit)
c2g2_add_test(test_values SOURCES test_values.cpp LABELS robustness unit LIBS c2g2_robustness_support)
# Loads models/default, through the C++ loader and the C ABI.
c2g2_add_test(test_model_values SOURCES test_model_values.cpp TORCH LABELS robustness unit
              LIBS c2g2_robustness_support c2g2_capi)

# A sample of tools/hostile_inputs.py's campaign (the fast input kinds, a few
# cases each) through the built c2g2 and c2g2-viewer: no crash, hang, unclear
# message or partial file.
find_program(C2G2_ROBUSTNESS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(C2G2_ROBUSTNESS_PYTHON AND TARGET c2g2 AND TARGET c2g2-viewer)
  add_test(NAME hostile_inputs_sample
           COMMAND ${C2G2_ROBUSTNESS_PYTHON} ${PROJECT_SOURCE_DIR}/tools/hostile_inputs.py --build ${CMAKE_BINARY_DIR}
                   --cases-per-kind 5 --jobs 1 --kinds "motion,character,retarget map,viewer script")
  set_tests_properties(hostile_inputs_sample PROPERTIES LABELS "robustness;tool;slow" TIMEOUT 1500)
endif()
