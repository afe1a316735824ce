#include "context/gl_context.h"

#include <stdexcept>

#include "gl/gl_functions.h"

namespace c2g2::viewer {

GlInfo activate_gl_context(GlContext& context) {
  try {
    context.make_current();
    load_gl_functions([&context](const char* name) { return context.get_proc_address(name); });
    return query_gl_info();
  } catch (const std::exception& error) {
    throw std::runtime_error(context.kind() + " context: " + error.what());
  }
}

}  // namespace c2g2::viewer
