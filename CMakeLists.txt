cmake_minimum_required(VERSION 3.25)
project(cohabit LANGUAGES CXX)

# ---- Language -------------------------------------------------------------
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

# ---- Options --------------------------------------------------------------
option(COHABIT_SANITIZE "Build everything with AddressSanitizer + UBSan" OFF)
option(COHABIT_WERROR "Treat compiler warnings as errors" OFF)
# libFuzzer harnesses (fuzz/, scripts/fuzz): clang only; builds just the libraries the harnesses
# link (planner, recognition, sim, executor, the loader), instrumented for coverage and with
# ASan + UBSan, and none of the program, renderer, tests or benchmarks.
option(COHABIT_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang)" OFF)

if(COHABIT_SANITIZE)
  set(_cohabit_san_flags -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_compile_options(${_cohabit_san_flags})
  add_link_options(${_cohabit_san_flags})
endif()

if(COHABIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COHABIT_FUZZ needs clang (libFuzzer); use the `fuzz` preset (clang++-14)")
  endif()
  if(COHABIT_SANITIZE)
    message(FATAL_ERROR "COHABIT_FUZZ brings its own sanitizers; leave COHABIT_SANITIZE off")
  endif()
  # Every library gets coverage edges for the fuzzer and the sanitizers; the harnesses add the
  # libFuzzer driver (fuzz/CMakeLists.txt). UB aborts instead of printing and going on, so the
  # fuzzer counts it as a crash.
  set(_cohabit_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  add_compile_options(${_cohabit_fuzz_flags})
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(CohabitWarnings)   # INTERFACE target cohabit_warnings
include(CohabitTargets)    # cohabit_add_library()

# Fail early on include-layering violations (also run as the CTest `layering`).
include(check_layering)

# Code includes project headers rooted at the repo root: "planner/belief.h".
include_directories(${PROJECT_SOURCE_DIR})

# ---- Dependencies (all from Debian packages; nothing is downloaded) -------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)   # liblbfgs (recognition/), osmesa (render/)
# Boost.Math (header-only): the normal quantile of the planner's discretised durations, the
# Student-t quantiles of the sweep's confidence intervals. Before the fuzz branch: the planner
# needs it there too.
find_package(Boost 1.74 REQUIRED)

if(COHABIT_FUZZ)
  enable_testing()
  add_subdirectory(planner)
  add_subdirectory(recognition)
  add_subdirectory(sim)
  add_subdirectory(executor)
  add_subdirectory(app)   # only the loader under COHABIT_FUZZ
  add_subdirectory(fuzz)
  return()
endif()

find_package(GTest REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(TBB REQUIRED)
find_package(benchmark REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

enable_testing()

add_subdirectory(planner)
add_subdirectory(recognition)
add_subdirectory(sim)
add_subdirectory(executor)
add_subdirectory(experiments)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(tests)
add_subdirectory(bench)
