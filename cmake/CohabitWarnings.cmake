# INTERFACE target carrying the project's warning flags. Every project target
# links it PRIVATE (libraries via cohabit_add_library, executables directly).
include_guard(GLOBAL)

add_library(cohabit_warnings INTERFACE)
target_compile_options(cohabit_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict (and a -Wmaybe-uninitialized twin) inside libstdc++'s own
# std::string operator+ at -O2/-O3: a false positive in the library header, GCC bug 105329,
# fixed in GCC 13. Silence exactly that warning on exactly that compiler.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(cohabit_warnings INTERFACE -Wno-restrict)
endif()
if(COHABIT_WERROR)
  target_compile_options(cohabit_warnings INTERFACE -Werror)
endif()
