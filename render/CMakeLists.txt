find_package(Freetype REQUIRED)

# render/ sees a read-only view of the world (sim/ types in render/scene.h); OSMesa for an
# off-screen GL context, libpng for the files, FreeType for text.
#
# OSMesa is not linked: it brings LLVM and some twenty libraries that every `cohabit` process
# would load at start. render/gl_api.cpp opens it with dlopen when the first picture is drawn;
# only its headers are used here, and its soname (the name libOSMesa.so points to) is baked in.
file(GLOB COHABIT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cohabit_add_library(cohabit_render ALIAS cohabit::render
  SOURCES ${COHABIT_RENDER_SOURCES}
  PUBLIC cohabit_sim PNG::PNG Freetype::Freetype
  PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(cohabit_render PRIVATE ${OSMESA_INCLUDE_DIRS})

pkg_get_variable(COHABIT_OSMESA_LIBDIR osmesa libdir)
set(COHABIT_OSMESA_DEFAULT "${COHABIT_OSMESA_LIBDIR}/libOSMesa.so")
if(IS_SYMLINK "${COHABIT_OSMESA_DEFAULT}")
  file(READ_SYMLINK "${COHABIT_OSMESA_DEFAULT}" COHABIT_OSMESA_TARGET)
  get_filename_component(COHABIT_OSMESA_DEFAULT "${COHABIT_OSMESA_TARGET}" NAME)
endif()
set(COHABIT_OSMESA_LIBRARY "${COHABIT_OSMESA_DEFAULT}" CACHE STRING
    "The OSMesa library render/ opens at run time (a soname or a path)")
set_source_files_properties(gl_api.cpp PROPERTIES
  COMPILE_DEFINITIONS "COHABIT_OSMESA_LIBRARY=\"${COHABIT_OSMESA_LIBRARY}\"")
message(STATUS "render: OSMesa opened at run time as ${COHABIT_OSMESA_LIBRARY}")
