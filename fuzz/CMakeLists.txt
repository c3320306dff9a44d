# libFuzzer harnesses (COHABIT_FUZZ=ON, the `fuzz` preset; scripts/fuzz runs them). The libraries
# are built with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt); the
# harnesses link the libFuzzer driver, which brings main().
add_library(cohabit_fuzz_mutator STATIC mutator.cpp)
target_link_libraries(cohabit_fuzz_mutator PUBLIC cohabit_planner PRIVATE cohabit_warnings)

#   harness -> libraries it links
set(COHABIT_FUZZ_HARNESSES
  fuzz_formula:cohabit_loader   # loads the vacuum example once, grounds each formula in it
  fuzz_problem:cohabit_loader
  fuzz_home:cohabit_loader
  fuzz_scenario:cohabit_loader
  fuzz_kasteren:cohabit_recognition)

foreach(entry IN LISTS COHABIT_FUZZ_HARNESSES)
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 harness)
  list(GET entry 1 lib)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE cohabit_warnings ${lib} cohabit_fuzz_mutator)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${harness} PRIVATE COHABIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${harness} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
