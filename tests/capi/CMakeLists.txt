# The C ABI (libc2g2.so): a C99 client of both headers, the C++ contract
# tests on a real model (the shipped models/default), the plugin part, and
# the exported symbol table.
set(c2g2_capi_test_pack ${PROJECT_SOURCE_DIR}/models/default)

# C99, pedantic: catches any C++-ism or non-C99 construct in the headers.
add_executable(test_capi_c test_capi_c.c)
set_target_properties(test_capi_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(test_capi_c PRIVATE -Wall -Wextra -pedantic -Werror)
target_include_directories(test_capi_c PRIVATE ${PROJECT_SOURCE_DIR}/plugin/include)
target_link_libraries(test_capi_c PRIVATE c2g2_capi)
if(TARGET c2g2_plugin)
  target_compile_definitions(test_capi_c PRIVATE C2G2_TEST_WITH_PLUGIN)
endif()
add_test(NAME capi_c_contract COMMAND test_capi_c)
set_tests_properties(capi_c_contract PROPERTIES LABELS "unit")

c2g2_add_test(test_capi SOURCES test_capi.cpp LABELS unit LIBS c2g2_capi)
target_compile_definitions(test_capi PRIVATE C2G2_CAPI_LIBRARY="$<TARGET_FILE:c2g2_capi>")

c2g2_add_test(test_capi_headers SOURCES test_capi_headers.cpp LABELS unit)
target_compile_definitions(test_capi_headers PRIVATE C2G2_HEADER="${PROJECT_SOURCE_DIR}/sdk/include/c2g2/c2g2.h"
                           C2G2_PLUGIN_HEADER="${PROJECT_SOURCE_DIR}/plugin/include/c2g2/c2g2_plugin.h")

if(TARGET c2g2_plugin)
  c2g2_add_test(test_capi_plugin SOURCES test_capi_plugin.cpp LABELS unit LIBS c2g2_capi)
endif()

if(TARGET engine_host)
  c2g2_add_test(test_engine_host SOURCES test_engine_host.cpp LABELS tool)
  target_compile_definitions(test_engine_host PRIVATE C2G2_ENGINE_HOST="$<TARGET_FILE:engine_host>"
                                                      C2G2_CAPI_LIBRARY="$<TARGET_FILE:c2g2_capi>")
  add_dependencies(test_engine_host engine_host c2g2_capi)
  if(TARGET engine_host_stream)
    target_compile_definitions(test_engine_host PRIVATE C2G2_ENGINE_HOST_STREAM="$<TARGET_FILE:engine_host_stream>")
    add_dependencies(test_engine_host engine_host_stream)
  endif()
endif()

if(TARGET engine_host_cpp)
  c2g2_add_test(test_engine_host_cpp SOURCES test_engine_host_cpp.cpp LABELS tool LIBS c2g2_capi)
  target_compile_definitions(test_engine_host_cpp PRIVATE C2G2_ENGINE_HOST_CPP="$<TARGET_FILE:engine_host_cpp>"
                                                          C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
  add_dependencies(test_engine_host_cpp engine_host_cpp)
endif()

# The exception guard on its own (its source compiled in; libc2g2.so hides it).
c2g2_add_test(test_capi_guard SOURCES test_capi_guard.cpp ${PROJECT_SOURCE_DIR}/sdk/runtime/capi/capi_guard.cpp
              TORCH LABELS unit)

# Host safety: nothing printed to stdout over a whole cycle and its errors,
# allocation failure as C2G2_OUT_OF_MEMORY.
if(TARGET c2g2_plugin)
  c2g2_add_test(test_capi_host_safety SOURCES test_capi_host_safety.cpp LABELS unit LIBS c2g2_capi)
  target_compile_definitions(test_capi_host_safety PRIVATE C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
endif()

# The header-only C++ wrapper (c2g2.hpp, c2g2_plugin.hpp) on the shipped model.
if(TARGET c2g2_plugin)
  c2g2_add_test(test_capi_cpp_wrapper SOURCES test_capi_cpp_wrapper.cpp LABELS unit LIBS c2g2_capi)
  target_compile_definitions(test_capi_cpp_wrapper PRIVATE C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
endif()

# plugin/python: the ctypes binding's own tests, on the shipped model pack
# (they exit 77, skipped, when the library is missing).
find_program(C2G2_CAPI_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(C2G2_CAPI_PYTHON AND TARGET c2g2_plugin)
  add_test(NAME capi_python_binding
           COMMAND ${C2G2_CAPI_PYTHON} ${PROJECT_SOURCE_DIR}/plugin/python/tests/test_c2g2.py -v)
  set_tests_properties(capi_python_binding PROPERTIES
                       ENVIRONMENT "C2G2_LIBRARY=$<TARGET_FILE:c2g2_capi>;C2G2_TEST_PACK=${c2g2_capi_test_pack};C2G2_DEFAULT_MODEL=${PROJECT_SOURCE_DIR}/models/default"
                       SKIP_RETURN_CODE 77
                       LABELS "unit")
  # Under a sanitizer the uninstrumented interpreter loads the sanitizer's
  # runtime first, as libc2g2.so needs it. Leak checking stays with the C and
  # C++ tests: at exit the interpreter keeps memory it never frees.
  if(C2G2_SANITIZER_RUNTIME)
    set_property(TEST capi_python_binding APPEND PROPERTY ENVIRONMENT_MODIFICATION
                 "LD_PRELOAD=set:${C2G2_SANITIZER_RUNTIME}" "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
endif()
# The binding's prototypes and structs against the headers' C2G2_API
# declarations: fails when a function is added, removed or changes arity on
# one side only. Reads text only (no library, no model).
if(C2G2_CAPI_PYTHON)
  add_test(NAME capi_python_binding_matches_headers
           COMMAND ${C2G2_CAPI_PYTHON} ${PROJECT_SOURCE_DIR}/plugin/python/tests/test_binding_matches_headers.py -v)
  set_tests_properties(capi_python_binding_matches_headers PROPERTIES
                       ENVIRONMENT "C2G2_HEADER=${PROJECT_SOURCE_DIR}/sdk/include/c2g2/c2g2.h;C2G2_PLUGIN_HEADER=${PROJECT_SOURCE_DIR}/plugin/include/c2g2/c2g2_plugin.h"
                       LABELS "unit")
endif()

# plugin/python as a package: its wheel built offline (pure, and with the
# library beside the package), each installed with pip into a fresh virtual
# environment and run from outside the source tree (skipped, 77, without
# python3-venv, python3-pip or python3-wheel).
if(C2G2_CAPI_PYTHON AND TARGET c2g2_plugin)
  add_test(NAME python_package_in_a_venv
           COMMAND ${C2G2_CAPI_PYTHON} ${PROJECT_SOURCE_DIR}/plugin/python/tests/test_package_install.py
                   ${CMAKE_CURRENT_BINARY_DIR}/python_package -v)
  set_tests_properties(python_package_in_a_venv PROPERTIES
                       ENVIRONMENT "C2G2_LIBRARY=$<TARGET_FILE:c2g2_capi>;C2G2_DEFAULT_MODEL=${PROJECT_SOURCE_DIR}/models/default;C2G2_BUILD_DIR=${PROJECT_BINARY_DIR}"
                       SKIP_RETURN_CODE 77
                       LABELS "python;tool" TIMEOUT 300)
endif()

# Install into a fresh prefix, then build an out-of-tree project against it
# (find_package and pkg-config). Needs the plugin (the consumer retargets).
find_program(C2G2_PKG_CONFIG pkg-config)
if(TARGET c2g2_plugin AND C2G2_PKG_CONFIG)
  add_test(NAME capi_out_of_tree_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DCC=${CMAKE_C_COMPILER}
                   -DCXX=${CMAKE_CXX_COMPILER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
  set_tests_properties(capi_out_of_tree_consumer PROPERTIES LABELS "tool" TIMEOUT 300)
endif()

# LeakSanitizer over a whole generate / in-between / retarget / sample /
# export cycle on the shipped model pack: engine_host with liblsan preloaded
# (no instrumented rebuild needed; LSan replaces the allocator). Any leak
# fails the test (exit 23).
if(TARGET engine_host AND c2g2_liblsan)
  add_test(NAME capi_engine_host_no_leaks
           COMMAND sh -c "LD_PRELOAD=\"$0\" LSAN_OPTIONS=exitcode=23 \"$1\" \"$2\" \"$3\" \"$4\""
                   ${c2g2_liblsan} $<TARGET_FILE:engine_host> $<TARGET_FILE:c2g2_capi> ${c2g2_capi_test_pack}
                   ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(capi_engine_host_no_leaks PROPERTIES LABELS "tool" TIMEOUT 600)
endif()

# The runtime stands apart from the offline tools: libc2g2.so links no
# offline library and holds no offline code, and the build's include check
# (cmake/CheckRuntimeIncludes.cmake) refuses a runtime file that includes an
# offline header.
find_program(C2G2_READELF readelf)
if(C2G2_READELF)
  add_test(NAME capi_library_is_runtime_only
           COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:c2g2_capi> -DREADELF=${C2G2_READELF}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/runtime_only_library.cmake)
  set_tests_properties(capi_library_is_runtime_only PROPERTIES LABELS "unit")
endif()
add_test(NAME runtime_include_check_refuses_offline_headers
         COMMAND ${CMAKE_COMMAND} -DFOLDERS=${C2G2_OFFLINE_FOLDERS}
                 -DROOTS=${CMAKE_CURRENT_SOURCE_DIR}/offline_include_fixture
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckRuntimeIncludes.cmake)
set_tests_properties(runtime_include_check_refuses_offline_headers PROPERTIES
                     LABELS "unit" PASS_REGULAR_EXPRESSION "bad_runtime_file.cpp: #include \"training/")

# A C program built against the frozen structs of an earlier header runs
# against this library (older, smaller struct sizes keep working).
add_executable(test_capi_frozen_abi test_capi_frozen_abi.c)
set_target_properties(test_capi_frozen_abi PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(test_capi_frozen_abi PRIVATE -Wall -Wextra -pedantic -Werror)
target_include_directories(test_capi_frozen_abi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_capi_frozen_abi PRIVATE c2g2_capi m)
add_test(NAME capi_frozen_abi COMMAND test_capi_frozen_abi ${PROJECT_SOURCE_DIR}/models/default)
set_tests_properties(capi_frozen_abi PROPERTIES LABELS "unit")

# Run options, option limits and cancellation through the C ABI, on the
# shipped model.
c2g2_add_test(test_capi_run_options SOURCES test_capi_run_options.cpp LABELS unit LIBS c2g2_capi)
target_compile_definitions(test_capi_run_options PRIVATE C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")

# Live streams; the four-stream soak takes a minute and is labelled slow.
c2g2_add_test(test_capi_stream SOURCES test_capi_stream.cpp LABELS unit TEST_LABELS "StreamSoak" slow LIBS c2g2_capi)
target_compile_definitions(test_capi_stream PRIVATE C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
