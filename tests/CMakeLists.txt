# Test suite. Labels: unit (fast, no data), golden (needs ../shared/golden),
# assets (needs ../shared/assets), slow (more than about 10 s on two cores),
# tool (runs an executable); the viewer's tests are labelled viewer, the C#
# binding's csharp, the installed Python package's python and the Blender
# add-on's blender. Without
# ../shared only the golden and assets tests skip: every other test makes
# its own speech (tests/support/spoken_speech.h, test_data.h), uses the
# built-in mannequin for a character and the shipped models/default (or a
# pack it makes) for a model.
include(C2g2DiscoverTests)

# c2g2_add_test(NAME SOURCES ... [OFFLINE] [TORCH] [LABELS ...] [TEST_LABELS REGEX LABEL ...] [LIBS ...])
# Links c2g2_runtime; OFFLINE adds c2g2_offline (training, datasets, corpus,
# mocap, metrics); TORCH links libtorch, for tests that run the models,
# samplers or trainers (and lets them include torch headers through a shared
# precompiled header). Without TORCH a test never loads libtorch.
# TEST_LABELS adds LABEL to the tests whose names match REGEX (see
# cmake/C2g2DiscoverTests.cmake).
function(c2g2_add_test name)
  cmake_parse_arguments(T "OFFLINE;TORCH" "" "SOURCES;LABELS;TEST_LABELS;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE c2g2_runtime c2g2_test_support GTest::gtest GTest::gtest_main ${T_LIBS})
  if(T_OFFLINE)
    target_link_libraries(${name} PRIVATE c2g2_offline)
  endif()
  if(T_TORCH)
    target_link_libraries(${name} PRIVATE c2g2_torch)
    target_precompile_headers(${name} REUSE_FROM c2g2_test_torch_pch)
  endif()
  c2g2_discover_tests(${name} LABELS ${T_LABELS} TEST_LABELS ${T_TEST_LABELS})
endfunction()

add_library(c2g2_test_support STATIC support/test_paths.cpp support/test_data.cpp support/schema_validation.cpp
                                     support/run_command.cpp)
target_include_directories(c2g2_test_support PUBLIC support)
target_link_libraries(c2g2_test_support PUBLIC c2g2_runtime GTest::gtest PRIVATE valijson)
# Defaults for where ../shared lives; the environment variables override them.
target_compile_definitions(c2g2_test_support PRIVATE
  C2G2_DEFAULT_GOLDEN_DIR="${C2G2_GOLDEN_DIR}" C2G2_DEFAULT_ASSETS_DIR="${C2G2_ASSETS_DIR}"
  C2G2_SCHEMA_DIR="${PROJECT_SOURCE_DIR}/assets_schema" C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")

# Speech spoken by espeak-ng, for tests that need speech but no recording.
add_library(c2g2_test_speech STATIC support/spoken_speech.cpp)
target_link_libraries(c2g2_test_speech PUBLIC c2g2_test_support PRIVATE c2g2_offline)

# One precompiled torch header shared by every test that uses torch.
add_executable(c2g2_test_torch_pch support/pch_anchor.cpp)
target_link_libraries(c2g2_test_torch_pch PRIVATE c2g2_torch GTest::gtest GTest::gtest_main)
target_precompile_headers(c2g2_test_torch_pch PRIVATE <torch/torch.h> <gtest/gtest.h>)

# Tiny datasets and recipes for tests that train.
add_library(c2g2_test_training STATIC support/tiny_training.cpp)
target_link_libraries(c2g2_test_training PUBLIC c2g2_offline c2g2_test_support c2g2_torch)

# Golden model packs for torch-using tests.
add_library(c2g2_test_golden_pack STATIC support/golden_pack.cpp)
target_link_libraries(c2g2_test_golden_pack PUBLIC c2g2_runtime c2g2_test_support c2g2_torch)
target_precompile_headers(c2g2_test_golden_pack REUSE_FROM c2g2_test_torch_pch)

# LeakSanitizer's runtime, for leak checks that preload it into an ordinary
# build (it replaces the allocator); empty when the compiler has none.
execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=liblsan.so OUTPUT_VARIABLE c2g2_liblsan
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT EXISTS "${c2g2_liblsan}")
  set(c2g2_liblsan "")
endif()

add_subdirectory(runtime)
add_subdirectory(offline)
add_subdirectory(conformance)
add_subdirectory(tools)
if(C2G2_BUILD_PLUGIN)
  add_subdirectory(plugin)
endif()
add_subdirectory(capi)
if(TARGET c2g2_plugin)
  add_subdirectory(csharp)
endif()
if(TARGET c2g2_blender_addon)
  add_subdirectory(blender)
endif()
add_subdirectory(robustness)
