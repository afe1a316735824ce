# The SDK is two libraries, one folder each:
#   runtime/  c2g2_runtime: what runs inside a game (formats, audio, motion,
#             the networks, the samplers, the engine, the C ABI). Only
#             model/, sampler/ and engine/gesture_engine.cpp include torch
#             headers. libc2g2.so (runtime/capi) links it, the plugin and
#             libtorch; libtorch stays private to libc2g2.so.
#   offline/  c2g2_offline: training, datasets, the synthetic corpus
#             (espeak-ng), mocap import (libzip), evaluation and metrics, for
#             the command line and tests. Never linked into libc2g2.so.
# No runtime or plugin file may include an offline header; the build checks it
# (cmake/CheckRuntimeIncludes.cmake) before compiling the runtime.

# Both are static libraries that compile with torch's headers but do not
# carry its link (cmake/C2g2Dependencies.cmake, c2g2_torch_headers): a binary
# that runs their torch code links c2g2_torch itself.

# c2g2_sources(TARGET [TORCH] files...): adds a folder's sources; only TORCH
# ones compile with the shared torch precompiled header.
function(c2g2_sources target)
  cmake_parse_arguments(S "TORCH" "" "" ${ARGN})
  target_sources(${target} PRIVATE ${S_UNPARSED_ARGUMENTS})
  if(NOT S_TORCH)
    set_source_files_properties(${S_UNPARSED_ARGUMENTS} TARGET_DIRECTORY ${target} PROPERTIES
      SKIP_PRECOMPILE_HEADERS ON)
  endif()
endfunction()

add_subdirectory(runtime)
add_subdirectory(offline)
