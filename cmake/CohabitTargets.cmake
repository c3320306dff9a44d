# Helpers shared by the per-folder CMakeLists.txt files.
include_guard(GLOBAL)

# cohabit_add_library(<name> [ALIAS <alias>] SOURCES <files...>
#                     [PUBLIC <libs...>] [PRIVATE <libs...>])
#
# Creates a STATIC library from SOURCES. When SOURCES is empty (the folder has
# no .cpp yet) an INTERFACE library is created instead, so configuration never
# fails; PUBLIC dependencies then become INTERFACE ones and PRIVATE ones are
# dropped (there is nothing to compile).
function(cohabit_add_library name)
  cmake_parse_arguments(ARG "" "ALIAS" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(ARG_SOURCES)
    add_library(${name} STATIC ${ARG_SOURCES})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE cohabit_warnings ${ARG_PRIVATE})
  else()
    message(STATUS "${name}: no .cpp files yet, defined as INTERFACE library")
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARG_PUBLIC})
  endif()
  if(ARG_ALIAS)
    add_library(${ARG_ALIAS} ALIAS ${name})
  endif()
endfunction()
