// The GL and OSMesa entry points the renderer calls, resolved from libOSMesa at first use.
//
// Why not link libOSMesa: it pulls in LLVM, Z3, libxml2 and ICU (20 shared libraries), which the
// dynamic loader would map and relocate at the start of every `cohabit` process, drawing or not:
// about 19 ms of a `cohabit plan` that plans nothing else. So render/ links only libdl; the first
// GL context opens the library (dlopen, soname chosen at configure time) and fills this table.
//
// Flow: create_gl_context() -> gl_api() loads once (thread-safe) -> canvas, font atlas and the
// OSMesa back end call `api.glClear(...)` through the table. A missing library is a RenderError
// at the first picture, not a failure to start.
#pragma once

// glBlendFuncSeparate is GL 1.4: declared by glext.h, exported by libOSMesa. Only the
// declarations are used (for the pointer types); nothing links against them.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

namespace cohabit::render {

// Every entry point used, once: the table's members and the names looked up.
#define COHABIT_GL_ENTRY_POINTS(X)                                                        \
  X(OSMesaCreateContextAttribs) X(OSMesaMakeCurrent) X(OSMesaDestroyContext)              \
  X(glBindTexture) X(glBlendFuncSeparate) X(glClear) X(glClearColor) X(glColorPointer)    \
  X(glDeleteTextures) X(glDisable) X(glDisableClientState) X(glDrawArrays) X(glEnable)     \
  X(glEnableClientState) X(glFinish) X(glGenTextures) X(glGetString) X(glLoadIdentity)     \
  X(glMatrixMode) X(glOrtho) X(glPixelStorei) X(glTexCoordPointer) X(glTexEnvi)            \
  X(glTexImage2D) X(glTexParameteri) X(glTexSubImage2D) X(glVertexPointer) X(glViewport)

/// Pointers to the GL and OSMesa functions, named as the functions are.
struct GlApi {
#define COHABIT_GL_MEMBER(name) decltype(&::name) name = nullptr;
  COHABIT_GL_ENTRY_POINTS(COHABIT_GL_MEMBER)
#undef COHABIT_GL_MEMBER
};

/// The table, loaded on the first call (later calls return it at once; safe from any thread).
/// Throws RenderError naming the library and dlerror() when it or an entry point is missing.
[[nodiscard]] const GlApi& gl_api();

/// The library gl_api() opens (a soname such as "libOSMesa.so.8", or a path).
[[nodiscard]] const char* gl_library_name() noexcept;

}  // namespace cohabit::render
