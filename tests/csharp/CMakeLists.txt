# The C# binding (plugin/csharp) under Debian's Mono (mono-mcs, mono-runtime,
# libmono-system-core4.0-cil; tools/setup.sh installs them). Labelled csharp:
#   csharp_abi_matches_c     the binding's structs against the C compiler's
#                            sizeof / offsetof (struct_layout.c), its P/Invoke
#                            declarations against the headers' C2G2_API functions
#   csharp_binding           the binding on the built-in model: a take, retargeted,
#                            sampled and exported, equal to the same calls in C
#                            (reference_take.c); errors, callbacks, streams
#   csharp_unity_package     the Unity package's layout (plugin/csharp/unity)
# Without mcs or mono the first two are registered as skipped (exit 77).
set(c2g2_csharp_dir ${PROJECT_SOURCE_DIR}/plugin/csharp)
set(c2g2_headers ${PROJECT_SOURCE_DIR}/sdk/include/c2g2/c2g2.h ${PROJECT_SOURCE_DIR}/plugin/include/c2g2/c2g2_plugin.h)

# The C side: layouts as this compiler makes them, and the reference results.
add_executable(csharp_struct_layout struct_layout.c)
set_target_properties(csharp_struct_layout PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(csharp_struct_layout PRIVATE -Wall -Wextra -pedantic -Werror)
target_include_directories(csharp_struct_layout PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include ${PROJECT_SOURCE_DIR}/plugin/include)
add_executable(csharp_reference_take reference_take.c)
set_target_properties(csharp_reference_take PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(csharp_reference_take PRIVATE -Wall -Wextra -pedantic -Werror)
target_include_directories(csharp_reference_take PRIVATE ${PROJECT_SOURCE_DIR}/plugin/include)
target_link_libraries(csharp_reference_take PRIVATE c2g2_capi)

add_test(NAME csharp_unity_package
         COMMAND ${CMAKE_COMMAND} -DASSEMBLE=${c2g2_csharp_dir}/unity/assemble_package.cmake
                 -DSOURCE_DIR=${c2g2_csharp_dir}/src -DLIBRARY=$<TARGET_FILE:c2g2_capi>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/unity_package -P ${CMAKE_CURRENT_SOURCE_DIR}/unity_package_test.cmake)
set_tests_properties(csharp_unity_package PROPERTIES LABELS "csharp;tool")

find_program(C2G2_MCS mcs)
find_program(C2G2_MONO mono)
if(NOT C2G2_MCS OR NOT C2G2_MONO)
  message(STATUS "tests/csharp: mcs or mono not found (apt-get install mono-mcs mono-runtime "
                 "libmono-system-core4.0-cil); the C# binding's tests are skipped")
  foreach(name csharp_abi_matches_c csharp_binding)
    add_test(NAME ${name} COMMAND sh -c "echo 'skipped: mcs or mono not found'; exit 77")
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "csharp;tool")
  endforeach()
  return()
endif()

# The binding as a library, and the two test programs, compiled with mcs.
file(GLOB_RECURSE c2g2_csharp_sources CONFIGURE_DEPENDS ${c2g2_csharp_dir}/src/*.cs)
list(SORT c2g2_csharp_sources)
set(c2g2_csharp_dll ${CMAKE_CURRENT_BINARY_DIR}/C2g2.dll)
set(c2g2_mcs_flags -nologo -debug -warnaserror+ -r:System.Core.dll)
add_custom_command(OUTPUT ${c2g2_csharp_dll}
                   COMMAND ${C2G2_MCS} ${c2g2_mcs_flags} -target:library -out:${c2g2_csharp_dll} ${c2g2_csharp_sources}
                   DEPENDS ${c2g2_csharp_sources} COMMENT "C#: C2g2.dll" VERBATIM)
set(c2g2_csharp_programs)
foreach(program AbiCheck BindingTest)
  set(exe ${CMAKE_CURRENT_BINARY_DIR}/${program}.exe)
  set(sources ${c2g2_csharp_dir}/tests/${program}.cs ${c2g2_csharp_dir}/tests/TestHarness.cs)
  add_custom_command(OUTPUT ${exe}
                     COMMAND ${C2G2_MCS} ${c2g2_mcs_flags} -target:exe -r:${c2g2_csharp_dll} -out:${exe} ${sources}
                     DEPENDS ${sources} ${c2g2_csharp_dll} COMMENT "C#: ${program}.exe" VERBATIM)
  list(APPEND c2g2_csharp_programs ${exe})
endforeach()
add_custom_target(c2g2_csharp ALL DEPENDS ${c2g2_csharp_dll} ${c2g2_csharp_programs})

add_test(NAME csharp_abi_matches_c
         COMMAND ${C2G2_MONO} --debug ${CMAKE_CURRENT_BINARY_DIR}/AbiCheck.exe $<TARGET_FILE:csharp_struct_layout> ${c2g2_headers})
set_tests_properties(csharp_abi_matches_c PROPERTIES LABELS "csharp;tool")

# Mono finds libc2g2.so ([DllImport("c2g2")]) through LD_LIBRARY_PATH.
add_test(NAME csharp_binding
         COMMAND ${C2G2_MONO} --debug ${CMAKE_CURRENT_BINARY_DIR}/BindingTest.exe ${PROJECT_SOURCE_DIR}/models/default
                 $<TARGET_FILE:csharp_reference_take> ${CMAKE_CURRENT_BINARY_DIR}/binding_work)
set_tests_properties(csharp_binding PROPERTIES
                     ENVIRONMENT "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:c2g2_capi>"
                     LABELS "csharp;tool" TIMEOUT 300)
# Under a sanitizer the uninstrumented runtime loads the sanitizer's runtime
# first, as libc2g2.so needs it (as for the Python binding's tests).
if(C2G2_SANITIZER_RUNTIME)
  set_property(TEST csharp_binding APPEND PROPERTY ENVIRONMENT_MODIFICATION
               "LD_PRELOAD=set:${C2G2_SANITIZER_RUNTIME}" "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()
