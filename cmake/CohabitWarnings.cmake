# INTERFACE target carrying the project's warning flags. Every project target
# links it PRIVATE (libraries via cohabit_add_library, executables directly).
include_guard(GLOBAL)

add_library(cohabit_warnings INTERFACE)
target_compile_options(cohabit_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(COHABIT_WERROR)
  target_compile_options(cohabit_warnings INTERFACE -Werror)
endif()
