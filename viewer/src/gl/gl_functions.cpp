#include "gl/gl_functions.h"

#include <stdexcept>
#include <string>

namespace c2g2::viewer {

GlFunctionTable gl_functions;

namespace {

bool loaded = false;

// Every listed function needs its glName macro too; a missing one fails
// here at compile time (no GL prototypes are declared to hide it).
#define C2G2_VIEWER_GL_REQUIRE_MACRO(Name, NAME) static_assert(sizeof(gl##Name) == sizeof(PFNGL##NAME##PROC));
C2G2_VIEWER_GL_FUNCTION_LIST(C2G2_VIEWER_GL_REQUIRE_MACRO)
#undef C2G2_VIEWER_GL_REQUIRE_MACRO

}  // namespace

void load_gl_functions(const GetProc& get_proc) {
  if (!get_proc) throw std::runtime_error("load_gl_functions: no get-proc-address function given");
  GlFunctionTable table;
  std::string missing;
  int missing_count = 0;
#define C2G2_VIEWER_GL_LOAD(Name, NAME)                                         \
  table.Name = reinterpret_cast<PFNGL##NAME##PROC>(get_proc("gl" #Name));      \
  if (table.Name == nullptr) {                                                  \
    missing += missing.empty() ? "gl" #Name : ", gl" #Name;                     \
    ++missing_count;                                                            \
  }
  C2G2_VIEWER_GL_FUNCTION_LIST(C2G2_VIEWER_GL_LOAD)
#undef C2G2_VIEWER_GL_LOAD
  if (missing_count > 0) {
    throw std::runtime_error("OpenGL 3.3 core loader: the context lacks " + std::to_string(missing_count) +
                             " function(s): " + missing);
  }
  gl_functions = table;
  loaded = true;
}

bool gl_functions_loaded() { return loaded; }

}  // namespace c2g2::viewer
