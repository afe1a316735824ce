# Assembles the Unity package com.c2g2.gestures into OUT/com.c2g2.gestures:
# package.json and Runtime/ (the assembly definition and GestureTake) from
# this folder, the binding's shared sources (plugin/csharp/src) in
# Runtime/Binding, and, given LIBRARY, the native library in
# Plugins/Linux/x86_64. Add it in Unity's Package Manager with "Add package
# from disk" (its package.json).
#   cmake -DOUT=DIR [-DLIBRARY=/path/to/libc2g2.so] -P assemble_package.cmake
if(NOT OUT)
  message(FATAL_ERROR "usage: cmake -DOUT=DIR [-DLIBRARY=libc2g2.so] -P assemble_package.cmake")
endif()
get_filename_component(here ${CMAKE_CURRENT_LIST_DIR} ABSOLUTE)
get_filename_component(sources ${here}/../src ABSOLUTE)
set(package ${OUT}/com.c2g2.gestures)
file(REMOVE_RECURSE ${package})
file(MAKE_DIRECTORY ${package}/Runtime/Binding)
file(COPY ${here}/package.json DESTINATION ${package})
file(COPY ${here}/Runtime/ DESTINATION ${package}/Runtime)
file(COPY ${sources}/ DESTINATION ${package}/Runtime/Binding FILES_MATCHING PATTERN "*.cs")
if(LIBRARY)
  get_filename_component(real ${LIBRARY} REALPATH)
  file(MAKE_DIRECTORY ${package}/Plugins/Linux/x86_64)
  file(COPY_FILE ${real} ${package}/Plugins/Linux/x86_64/libc2g2.so)
endif()
message(STATUS "Unity package: ${package}")
