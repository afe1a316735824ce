// A headless OpenGL 3.3 core context from OSMesa (Mesa's off-screen
// renderer, llvmpipe), for --headless runs and render tests.
//
// libOSMesa.so.8 is dlopen()ed on first use, never linked: linked, it would
// export its own gl* symbols into the process next to GLFW's libGL.
#ifndef C2G2_VIEWER_CONTEXT_OSMESA_CONTEXT_H
#define C2G2_VIEWER_CONTEXT_OSMESA_CONTEXT_H

#include <cstdint>
#include <string>
#include <vector>

#include "context/gl_context.h"

namespace c2g2::viewer {

struct OsmesaApi;  // the library's entry points, defined in osmesa_context.cpp

class OsmesaContext final : public GlContext {
 public:
  static constexpr const char* kDefaultLibrary = "libOSMesa.so.8";
  static constexpr int kMaxSize = 16384;

  // A 3.3 core context drawing into a width × height RGBA buffer (the
  // default framebuffer; the viewer renders into FBOs and only needs it to
  // exist). Throws std::runtime_error naming what failed: loading the
  // library (with dlerror's reason), a missing entry point, creating the
  // 3.3 core context, or making it current.
  explicit OsmesaContext(int width = 64, int height = 64, const std::string& library = kDefaultLibrary);
  // Whether `library` loads and has the entry points (it stays loaded), so
  // callers can tell "OSMesa is not installed" from "OSMesa failed".
  static bool library_available(const std::string& library = kDefaultLibrary);
  ~OsmesaContext() override;

  // New default-framebuffer size (the context stays current).
  void resize(int width, int height);

  void make_current() override;
  FramebufferSize framebuffer_size() const override;
  GlProc get_proc_address(const char* name) const override;
  void present() override;
  std::string kind() const override { return "OSMesa"; }

 private:
  const OsmesaApi* api_ = nullptr;  // process-wide

  void* context_ = nullptr;   // OSMesaContext
  void (*finish_)() = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_CONTEXT_OSMESA_CONTEXT_H
