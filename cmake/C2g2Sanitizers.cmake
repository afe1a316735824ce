# C2G2_SANITIZE=address builds every target with AddressSanitizer and
# UndefinedBehaviorSanitizer (any UBSan report ends the process, so it fails
# the test); C2G2_SANITIZE=thread with ThreadSanitizer. Empty: no sanitizer.
# tools/sanitize.sh and the asan / tsan presets (CMakePresets.json) set it.
set(C2G2_SANITIZE "" CACHE STRING "Sanitizer build: address (ASan+UBSan), thread (TSan) or empty")
set_property(CACHE C2G2_SANITIZE PROPERTY STRINGS "" address thread)

if(C2G2_SANITIZE STREQUAL "address")
  set(c2g2_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  set(c2g2_sanitizer_runtime libasan.so)
elseif(C2G2_SANITIZE STREQUAL "thread")
  set(c2g2_sanitize_flags -fsanitize=thread)
  set(c2g2_sanitizer_runtime libtsan.so)
elseif(NOT C2G2_SANITIZE STREQUAL "")
  message(FATAL_ERROR "C2G2_SANITIZE must be address, thread or empty, not '${C2G2_SANITIZE}'")
endif()

if(c2g2_sanitize_flags)
  add_compile_options(${c2g2_sanitize_flags} -fno-omit-frame-pointer)
  add_link_options(${c2g2_sanitize_flags})
  # An uninstrumented host program (the Python interpreter) must load the
  # sanitizer's runtime first; tests that run one preload these files. The C++
  # runtime comes with it: the sanitizer intercepts __cxa_throw, and finds the
  # real one only if libstdc++ is loaded when it starts (Python loads it later,
  # with libc2g2.so, and the first exception would stop the process).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${c2g2_sanitizer_runtime}
                  OUTPUT_VARIABLE c2g2_sanitizer_library OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6
                  OUTPUT_VARIABLE c2g2_cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(C2G2_SANITIZER_RUNTIME "${c2g2_sanitizer_library}:${c2g2_cxx_runtime}")
endif()
