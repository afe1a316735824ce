# c2g2_discover_tests(TARGET LABELS ...): registers a GoogleTest executable's
# tests with CTest and labels each one. gtest_discover_tests flattens
# list-valued PROPERTIES, so the labels are applied by a script that runs
# after discovery. Shared by tests/ and tests/viewer/ (which also builds on
# its own against an installed SDK).
include(GoogleTest)

function(c2g2_discover_tests target)
  cmake_parse_arguments(D "" "" "LABELS" ${ARGN})
  gtest_discover_tests(${target} TEST_LIST ${target}_TESTS DISCOVERY_TIMEOUT 60)
  file(CONFIGURE OUTPUT ${target}_properties.cmake CONTENT [[
foreach(test IN LISTS @target@_TESTS)
  set_tests_properties("${test}" PROPERTIES LABELS "@D_LABELS@")
endforeach()
]] @ONLY)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${target}_properties.cmake)
endfunction()
