# Viewer tests: plain GoogleTest against the viewer's components and the
# public C ABI (no SDK internals). Labels: viewer, plus assets / slow / tool.
find_package(GTest REQUIRED)
include(${C2G2_VIEWER_ROOT}/cmake/C2g2DiscoverTests.cmake)

# c2g2_viewer_add_test(NAME SOURCES ... [LABELS ...] [TEST_LABELS REGEX LABEL ...] [LIBS ...] [ENVIRONMENT VAR=VALUE])
function(c2g2_viewer_add_test name)
  cmake_parse_arguments(T "" "ENVIRONMENT" "SOURCES;LABELS;TEST_LABELS;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    C2G2_TEST_ASSETS_DIR="${C2G2_ASSETS_DIR}" C2G2_TEST_GOLDEN_DIR="${C2G2_GOLDEN_DIR}"
    C2G2_TEST_SOURCE_DIR="${C2G2_VIEWER_ROOT}" C2G2_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  c2g2_discover_tests(${name} LABELS viewer ${T_LABELS} TEST_LABELS ${T_TEST_LABELS} ENVIRONMENT "${T_ENVIRONMENT}")
endfunction()

# Under AddressSanitizer, the tests that open a GLFW window leave Mesa's
# GLX driver state behind, in driver code unloaded before LeakSanitizer runs:
# its reports name no library, so no suppression can match them. These tests
# run without the leak check (memory errors are still caught); the OSMesa
# tests and everything else keep it (docs/sanitizers.md).
set(c2g2_window_test_environment "")
if(C2G2_SANITIZE STREQUAL "address")
  set(c2g2_window_test_environment "ASAN_OPTIONS=detect_leaks=0:check_initialization_order=1:allocator_may_return_null=1")
endif()

foreach(component render document timeline app)
  add_subdirectory(${component})
endforeach()
