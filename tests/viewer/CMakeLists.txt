# Viewer tests: plain GoogleTest against the viewer's components and the
# public C ABI (no SDK internals). Labels: viewer, plus assets / slow / tool.
find_package(GTest REQUIRED)
include(${C2G2_VIEWER_ROOT}/cmake/C2g2DiscoverTests.cmake)

# c2g2_viewer_add_test(NAME SOURCES ... [LABELS ...] [TEST_LABELS REGEX LABEL ...] [LIBS ...])
function(c2g2_viewer_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LABELS;TEST_LABELS;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    C2G2_TEST_ASSETS_DIR="${C2G2_ASSETS_DIR}" C2G2_TEST_GOLDEN_DIR="${C2G2_GOLDEN_DIR}"
    C2G2_TEST_SOURCE_DIR="${C2G2_VIEWER_ROOT}" C2G2_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  c2g2_discover_tests(${name} LABELS viewer ${T_LABELS} TEST_LABELS ${T_TEST_LABELS})
endfunction()

foreach(component render document timeline app)
  add_subdirectory(${component})
endforeach()
