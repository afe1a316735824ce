// <GL/osmesa.h> brings <GL/gl.h>: this file must not include gl/gl_functions.h
// and reaches GL only through OSMesaGetProcAddress.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <mutex>
#include <stdexcept>
#include <string>

#include "context/osmesa_context.h"

namespace c2g2::viewer {

// The entry points of the loaded libOSMesa. It is loaded once and never
// unloaded: Mesa and LLVM keep process-wide state that does not survive
// dlclose while other code may still hold pointers into it.
struct OsmesaApi {
  decltype(&::OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&::OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&::OSMesaMakeCurrent) make_current = nullptr;
  decltype(&::OSMesaGetProcAddress) get_proc_address = nullptr;
};

namespace {

template <typename Function>
void resolve(void* library, const std::string& library_name, const char* symbol, Function* out) {
  void* address = dlsym(library, symbol);
  if (address == nullptr) {
    throw std::runtime_error("OSMesa: " + library_name + " has no " + symbol +
                             " (OpenGL 3.3 core needs OSMesa from Mesa 11.2 or newer)");
  }
  *out = reinterpret_cast<Function>(address);
}

const OsmesaApi* load_api(const std::string& library_name) {
  static std::mutex mutex;
  static std::string loaded_name;
  static OsmesaApi api;
  std::lock_guard<std::mutex> lock(mutex);
  if (!loaded_name.empty()) {
    if (loaded_name != library_name) {
      throw std::runtime_error("OSMesa: " + loaded_name + " is already loaded; cannot also load " + library_name);
    }
    return &api;
  }
  // RTLD_LOCAL: OSMesa's own gl* symbols stay out of the global namespace.
  void* library = dlopen(library_name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* reason = dlerror();
    throw std::runtime_error("OSMesa: cannot load " + library_name + ": " + (reason ? reason : "unknown reason") +
                             " (on Debian: apt-get install libosmesa6)");
  }
  OsmesaApi resolved;
  try {
    resolve(library, library_name, "OSMesaCreateContextAttribs", &resolved.create_context_attribs);
    resolve(library, library_name, "OSMesaDestroyContext", &resolved.destroy_context);
    resolve(library, library_name, "OSMesaMakeCurrent", &resolved.make_current);
    resolve(library, library_name, "OSMesaGetProcAddress", &resolved.get_proc_address);
  } catch (...) {
    dlclose(library);
    throw;
  }
  api = resolved;
  loaded_name = library_name;
  return &api;
}

void check_size(int width, int height) {
  if (width < 1 || height < 1 || width > OsmesaContext::kMaxSize || height > OsmesaContext::kMaxSize) {
    throw std::runtime_error("OSMesa: framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(OsmesaContext::kMaxSize));
  }
}

}  // namespace

OsmesaContext::OsmesaContext(int width, int height, const std::string& library) {
  check_size(width, height);
  api_ = load_api(library);
  const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA,         OSMESA_DEPTH_BITS,
                            24,                  OSMESA_STENCIL_BITS, 8,
                            OSMESA_ACCUM_BITS,   0,                   OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  context_ = api_->create_context_attribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error("OSMesa: OSMesaCreateContextAttribs could not create an OpenGL 3.3 core context (" +
                             library + ")");
  }
  try {
    finish_ = reinterpret_cast<void (*)()>(api_->get_proc_address("glFinish"));
    if (finish_ == nullptr) throw std::runtime_error("OSMesa: " + library + " has no glFinish");
    resize(width, height);
  } catch (...) {
    api_->destroy_context(static_cast<OSMesaContext>(context_));
    throw;
  }
}

bool OsmesaContext::library_available(const std::string& library) {
  try {
    load_api(library);
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

OsmesaContext::~OsmesaContext() { api_->destroy_context(static_cast<OSMesaContext>(context_)); }

void OsmesaContext::resize(int width, int height) {
  check_size(width, height);
  buffer_.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
  width_ = width;
  height_ = height;
  make_current();
}

void OsmesaContext::make_current() {
  if (!api_->make_current(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " RGBA buffer");
  }
}

FramebufferSize OsmesaContext::framebuffer_size() const { return {width_, height_}; }

GlProc OsmesaContext::get_proc_address(const char* name) const { return api_->get_proc_address(name); }

void OsmesaContext::present() { finish_(); }

}  // namespace c2g2::viewer
