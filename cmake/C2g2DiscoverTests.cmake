# c2g2_discover_tests(TARGET LABELS ... [TEST_LABELS REGEX LABEL ...] [ENVIRONMENT VAR=VALUE]):
# registers a GoogleTest executable's tests with CTest and labels each one
# with LABELS (and the one ENVIRONMENT setting, if any), plus LABEL for each
# test whose name matches REGEX (pairs, e.g.
# TEST_LABELS "ThirdParty" assets "^Cli.Generates" slow; no backslashes, the
# regex is written into a script). gtest_discover_tests
# flattens list-valued PROPERTIES, so the labels are applied by a script that
# runs after discovery. Shared by tests/ and tests/viewer/ (which also builds
# on its own against an installed SDK).
include(GoogleTest)
# Listing an instrumented test executable's tests, niced, while other jobs
# build, can take minutes; the sanitizer presets raise this.
set(C2G2_TEST_DISCOVERY_TIMEOUT 60 CACHE STRING "Seconds a test executable may take to list its tests")

function(c2g2_discover_tests target)
  cmake_parse_arguments(D "" "ENVIRONMENT" "LABELS;TEST_LABELS" ${ARGN})
  list(LENGTH D_TEST_LABELS n)
  math(EXPR odd "${n} % 2")
  if(odd)
    message(FATAL_ERROR "c2g2_discover_tests(${target}): TEST_LABELS takes REGEX LABEL pairs")
  endif()
  set(properties)
  if(D_ENVIRONMENT)
    set(properties PROPERTIES ENVIRONMENT "${D_ENVIRONMENT}")
  endif()
  gtest_discover_tests(${target} TEST_LIST ${target}_TESTS DISCOVERY_TIMEOUT ${C2G2_TEST_DISCOVERY_TIMEOUT} ${properties})
  file(CONFIGURE OUTPUT ${target}_properties.cmake CONTENT [[
set(rules "@D_TEST_LABELS@")
list(LENGTH rules rule_count)
foreach(test IN LISTS @target@_TESTS)
  set(labels "@D_LABELS@")
  set(i 0)
  while(i LESS rule_count)
    math(EXPR j "${i} + 1")
    list(GET rules ${i} regex)
    list(GET rules ${j} label)
    if(test MATCHES "${regex}")
      list(APPEND labels ${label})
    endif()
    math(EXPR i "${i} + 2")
  endwhile()
  set_tests_properties("${test}" PROPERTIES LABELS "${labels}")
endforeach()
]] @ONLY)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${target}_properties.cmake)
endfunction()
