// Dear ImGui's OpenGL3 renderer backend, Debian's unmodified 1.86 source,
// compiled against our loader instead of its embedded one (which only knows
// libGL.so.1 through glXGetProcAddress, so it cannot run on OSMesa). The
// source path comes from CMake (C2G2_IMGUI_OPENGL3_BACKEND_SOURCE).
#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#include "gl/gl_functions.h"

#include C2G2_IMGUI_OPENGL3_BACKEND_SOURCE
