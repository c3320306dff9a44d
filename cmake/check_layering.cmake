# Include-layering check.
#
# Scans *.h, *.hpp and *.cpp under each project folder of ROOT for
# `#include "X/..."` (or <X/...>) and fails, naming file:line and the include,
# when a folder includes a layer it must not see:
#
#   planner/      -> none of recognition, sim, executor, experiments, render, app
#   recognition/  -> none of planner, sim, executor, experiments, render, app
#   sim/          -> none of planner, recognition, executor, experiments, render, app
#   render/       -> none of planner, recognition, executor, experiments, app (sim/ is
#                    allowed: render sees a read-only view of the world)
#   executor/     -> none of experiments, render, app
#   experiments/  -> neither render nor app (the YAML loader and the process runner
#                    are passed in as callbacks: experiments/hooks.h)
#   app/          -> anything but fuzz/
#   fuzz/         -> neither render nor experiments (the harnesses feed the input readers only);
#                    no folder includes fuzz/ (harnesses and their mutator are no library)
#
# Usage:
#   cmake -DROOT=<repo root> -P cmake/check_layering.cmake   (script mode)
#   include(check_layering)                                  (configure time;
#                                                             ROOT = project root)
# tests/layering (fixtures for the self-test) is never part of the real scan.

set(COHABIT_LAYER_FORBIDDEN_planner     recognition sim executor experiments render app fuzz)
set(COHABIT_LAYER_FORBIDDEN_recognition planner sim executor experiments render app fuzz)
set(COHABIT_LAYER_FORBIDDEN_sim         planner recognition executor experiments render app fuzz)
set(COHABIT_LAYER_FORBIDDEN_render      planner recognition executor experiments app fuzz)
set(COHABIT_LAYER_FORBIDDEN_executor    experiments render app fuzz)
set(COHABIT_LAYER_FORBIDDEN_experiments render app fuzz)
set(COHABIT_LAYER_FORBIDDEN_app         fuzz)
set(COHABIT_LAYER_FORBIDDEN_fuzz        render experiments)
set(COHABIT_LAYERS planner recognition sim render executor experiments app fuzz)

function(cohabit_check_layering root)
  get_filename_component(root "${root}" ABSOLUTE)
  if(NOT IS_DIRECTORY "${root}")
    message(FATAL_ERROR "check_layering: ROOT '${root}' is not a directory")
  endif()
  set(violations "")
  set(scanned 0)
  foreach(layer IN LISTS COHABIT_LAYERS)
    set(forbidden ${COHABIT_LAYER_FORBIDDEN_${layer}})
    if(NOT forbidden OR NOT IS_DIRECTORY "${root}/${layer}")
      continue()
    endif()
    list(JOIN forbidden "|" alt)
    # Optional leading ../ so "../sim/x.h" is caught too.
    set(include_re "^[ \t]*#[ \t]*include[ \t]*[\"<](\\.\\./)*(${alt})/[^\">]*[\">]")
    file(GLOB_RECURSE files LIST_DIRECTORIES false
      "${root}/${layer}/*.h" "${root}/${layer}/*.hpp" "${root}/${layer}/*.cpp")
    list(SORT files)
    foreach(file IN LISTS files)
      file(RELATIVE_PATH rel "${root}" "${file}")
      if(rel MATCHES "^tests/layering/")
        continue()
      endif()
      math(EXPR scanned "${scanned} + 1")
      file(READ "${file}" content)
      # Cheap pre-filter before splitting into numbered lines.
      if(NOT content MATCHES "#[ \t]*include[ \t]*[\"<](\\.\\./)*(${alt})/")
        continue()
      endif()
      # Turn the file into a CMake list of lines. Characters that are special
      # in lists (; [ ] \) are masked first so line numbers stay exact.
      string(REPLACE "\\" "<bs>" content "${content}")
      string(REPLACE ";" "<sc>" content "${content}")
      string(REPLACE "[" "<lb>" content "${content}")
      string(REPLACE "]" "<rb>" content "${content}")
      string(REPLACE "\r" "" content "${content}")
      string(REPLACE "\n" ";" lines "${content}")
      set(lineno 0)
      foreach(line IN LISTS lines)
        math(EXPR lineno "${lineno} + 1")
        if(line MATCHES "${include_re}")
          string(STRIP "${CMAKE_MATCH_0}" inc)
          string(REPLACE "<bs>" "\\" inc "${inc}")
          list(APPEND violations
            "${rel}:${lineno}: ${layer}/ must not include ${CMAKE_MATCH_2}/: ${inc}")
        endif()
      endforeach()
    endforeach()
  endforeach()
  if(violations)
    list(LENGTH violations n)
    list(JOIN violations "\n  " text)
    message(FATAL_ERROR "check_layering: ${n} layering violation(s) under ${root}:\n  ${text}\n")
  endif()
  message(STATUS "check_layering: ${scanned} files OK under ${root}")
endfunction()

if(CMAKE_SCRIPT_MODE_FILE)
  if(NOT DEFINED ROOT)
    message(FATAL_ERROR "check_layering: pass -DROOT=<repo root>")
  endif()
  cohabit_check_layering("${ROOT}")
else()
  cohabit_check_layering("${PROJECT_SOURCE_DIR}")
endif()
