find_package(Freetype REQUIRED)

file(GLOB COHABIT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cohabit_add_library(cohabit_render ALIAS cohabit::render
  SOURCES ${COHABIT_RENDER_SOURCES}
  PUBLIC PkgConfig::OSMESA PNG::PNG Freetype::Freetype)
