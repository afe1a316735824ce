# The c2g2 command line, driven end to end.
c2g2_add_test(test_cli SOURCES test_cli.cpp LABELS tool TEST_LABELS "^Cli.(Pins|SameSeed|Inbetween|BadInputs)" slow
              LIBS c2g2_test_speech)
target_compile_definitions(test_cli PRIVATE C2G2_CLI_PATH="$<TARGET_FILE:c2g2>")
add_dependencies(test_cli c2g2)
# c2g2 batch on small manifests, two DDIM steps a line (about ten seconds).
c2g2_add_test(test_batch_cli SOURCES test_batch_cli.cpp LABELS tool LIBS c2g2_test_speech)
target_compile_definitions(test_batch_cli PRIVATE C2G2_CLI_PATH="$<TARGET_FILE:c2g2>")
add_dependencies(test_batch_cli c2g2)
c2g2_add_test(test_training_cli SOURCES test_training_cli.cpp OFFLINE LABELS tool TEST_LABELS "^TrainingCli.TrainsResumes" slow
              LIBS c2g2_test_training)
target_compile_definitions(test_training_cli PRIVATE C2G2_CLI_PATH="$<TARGET_FILE:c2g2>"
                           C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
add_dependencies(test_training_cli c2g2)
# Data-parallel training on 127.0.0.1 over Gloo: a minute or two on two cores
# (vqvae and ldm, 50 steps, one process and two ranks).
c2g2_add_test(test_data_parallel_cli SOURCES test_data_parallel_cli.cpp OFFLINE LABELS tool slow
              LIBS c2g2_test_training)
target_compile_definitions(test_data_parallel_cli PRIVATE C2G2_CLI_PATH="$<TARGET_FILE:c2g2>")
add_dependencies(test_data_parallel_cli c2g2)

# A short soak: four sessions sharing the shipped model for 28 seconds under
# random cancels, memory compared after 20 s of warm-up (the full soak is
# eight sessions for ten minutes, see docs/host_safety.md).
add_test(NAME soak_sessions_short
         COMMAND c2g2_soak --model ${PROJECT_SOURCE_DIR}/models/default --sessions 4 --seconds 28 --warmup 20)
set_tests_properties(soak_sessions_short PROPERTIES LABELS "tool;slow" TIMEOUT 300)
# The same with LeakSanitizer preloaded (it replaces the allocator; no
# instrumented build needed): any leak over the runs and cancels fails it.
if(c2g2_liblsan)
  add_test(NAME soak_sessions_no_leaks
           COMMAND ${CMAKE_COMMAND} -E env LD_PRELOAD=${c2g2_liblsan} LSAN_OPTIONS=exitcode=23
                   $<TARGET_FILE:c2g2_soak> --model ${PROJECT_SOURCE_DIR}/models/default --sessions 4 --seconds 20)
  set_tests_properties(soak_sessions_no_leaks PROPERTIES LABELS "tool;slow" TIMEOUT 300)
endif()

# tests/tools: tests of the Python tools, run with Debian's interpreter (the one
# python3-torch and python3-numpy install into), not whichever python3 is on PATH.
find_program(C2G2_TOOLS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH
             DOC "Python 3 with torch and numpy, for tools/convert and its tests")
if(NOT C2G2_TOOLS_PYTHON)
  message(STATUS "tests/tools: /usr/bin/python3 not found; convert_official_checkpoint and convert_official_fgd "
                 "tests not registered")
  return()
endif()
execute_process(COMMAND "${C2G2_TOOLS_PYTHON}" -c "import torch, numpy"
                RESULT_VARIABLE c2g2_tools_python_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT c2g2_tools_python_rc EQUAL 0)
  message(STATUS "tests/tools: ${C2G2_TOOLS_PYTHON} lacks torch or numpy (install python3-torch python3-numpy); "
                 "convert_official_checkpoint and convert_official_fgd tests not registered")
  return()
endif()

# About a minute on two cores: two dozen converter runs, each importing torch.
add_test(NAME convert_official_checkpoint
         COMMAND "${C2G2_TOOLS_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_convert_official_checkpoint.py")
set_tests_properties(convert_official_checkpoint PROPERTIES
                     LABELS "tool;golden;slow"
                     ENVIRONMENT "C2G2_DEFAULT_GOLDEN_DIR=${C2G2_GOLDEN_DIR};C2G2_CLI=$<TARGET_FILE:c2g2>"
                     SKIP_RETURN_CODE 77
                     TIMEOUT 900)

# Half a minute on two cores: about fifteen converter runs on a small random-weight
# evaluator checkpoint the test builds, against the repository's models/default.
add_test(NAME convert_official_fgd
         COMMAND "${C2G2_TOOLS_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_convert_official_fgd.py")
set_tests_properties(convert_official_fgd PROPERTIES LABELS "tool;slow" TIMEOUT 600)

# A few seconds: converts small derived-cache LMDBs the test writes itself;
# skipped (77) when python3-lmdb is not installed.
add_test(NAME convert_ted_lmdb
         COMMAND "${C2G2_TOOLS_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_convert_ted_lmdb.py")
set_tests_properties(convert_ted_lmdb PROPERTIES LABELS "tool" SKIP_RETURN_CODE 77 TIMEOUT 300)
