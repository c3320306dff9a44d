#include "render/gl_api.h"

#include <dlfcn.h>

#include <string>

#include "render/gl_context.h"

#ifndef COHABIT_OSMESA_LIBRARY
#define COHABIT_OSMESA_LIBRARY "libOSMesa.so.8"
#endif

namespace cohabit::render {

namespace {

std::string dl_error_text() {
  const char* text = dlerror();
  return text == nullptr ? std::string("unknown error") : std::string(text);
}

GlApi load() {
  // RTLD_LOCAL: nothing else in the process resolves against Mesa's symbols by accident.
  // The handle is never closed: Mesa keeps thread-local state and atexit handlers.
  void* library = dlopen(COHABIT_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr)
    throw RenderError(std::string("OSMesa: cannot load ") + COHABIT_OSMESA_LIBRARY + " (" + dl_error_text() +
                      "); install libosmesa6 to draw pictures");
  GlApi api;
#define COHABIT_GL_RESOLVE(name)                                                                     \
  api.name = reinterpret_cast<decltype(api.name)>(dlsym(library, #name));                           \
  if (api.name == nullptr)                                                                           \
    throw RenderError(std::string("OSMesa: ") + COHABIT_OSMESA_LIBRARY + " has no " #name " (" +     \
                      dl_error_text() + ")");
  COHABIT_GL_ENTRY_POINTS(COHABIT_GL_RESOLVE)
#undef COHABIT_GL_RESOLVE
  return api;
}

}  // namespace

const GlApi& gl_api() {
  static const GlApi api = load();
  return api;
}

const char* gl_library_name() noexcept { return COHABIT_OSMESA_LIBRARY; }

}  // namespace cohabit::render
