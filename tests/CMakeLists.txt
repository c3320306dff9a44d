include(GoogleTest)

# One GoogleTest executable per tests/<folder> that contains *.cpp files.
#   folder -> project library under test (lib1+lib2: several)
set(COHABIT_TEST_SUITES
  planner:cohabit_loader   # planner tests read problems written in YAML (the loader links the planner)
  app:cohabit_loader
  sim:cohabit_sim
  recognition:cohabit_recognition
  render:cohabit_render
  executor:cohabit_executor+cohabit_loader   # executor tests load YAML problems too
  experiments:cohabit_experiments+cohabit_loader  # the tests inject the YAML loader
  scenarios:nlohmann_json::nlohmann_json)  # whole `cohabit run`s of shipped scenarios, read from their files

foreach(suite IN LISTS COHABIT_TEST_SUITES)
  string(REPLACE ":" ";" suite "${suite}")
  list(GET suite 0 folder)
  list(GET suite 1 lib)
  string(REPLACE "+" ";" lib "${lib}")  # folder:lib1+lib2 links several libraries
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT test_sources)
    continue()
  endif()
  set(target test_${folder})
  add_executable(${target} ${test_sources})
  target_link_libraries(${target} PRIVATE cohabit_warnings ${lib} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${target} PRIVATE
    COHABIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COHABIT_BINARY="$<TARGET_FILE:cohabit>")
  # Tests may run the command line, so make sure it is built first.
  add_dependencies(${target} cohabit)
  # Labelled by folder, so a subset can be chosen by library (`ctest -L planner`; scripts/asan).
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
endforeach()

# app/ is no library, but its policy pictures, option numbers and output folders are tested as
# functions: compile them into test_app.
target_sources(test_app PRIVATE ${PROJECT_SOURCE_DIR}/app/policy_picture.cpp ${PROJECT_SOURCE_DIR}/app/process.cpp
                               ${PROJECT_SOURCE_DIR}/app/policy_agendas.cpp ${PROJECT_SOURCE_DIR}/app/run_timeline.cpp
                               ${PROJECT_SOURCE_DIR}/app/cli_numbers.cpp ${PROJECT_SOURCE_DIR}/app/output_folder.cpp)
# ... and the frames' scenes of a run (tests/app/frame_labels_test.cpp).
target_sources(test_app PRIVATE ${PROJECT_SOURCE_DIR}/app/frames.cpp ${PROJECT_SOURCE_DIR}/app/frames_html.cpp
                               ${PROJECT_SOURCE_DIR}/app/runnable_scenario.cpp)
target_link_libraries(test_app PRIVATE cohabit_experiments cohabit_render CLI11::CLI11)

# Include-layering rules (cmake/check_layering.cmake).
add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)

# Self-test: the checker must reject a tree with a known violation ...
set(_bad_root ${CMAKE_CURRENT_SOURCE_DIR}/layering/fixture_bad)
add_test(NAME layering_detects_violation
  COMMAND ${CMAKE_COMMAND} -DROOT=${_bad_root}
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering_detects_violation PROPERTIES WILL_FAIL TRUE)
# ... and name the offending file:line and include (not just fail somehow).
add_test(NAME layering_reports_location
  COMMAND ${CMAKE_COMMAND} -DROOT=${_bad_root}
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering_reports_location PROPERTIES
  PASS_REGULAR_EXPRESSION "planner/bad\\.h:[0-9]+: .*sim/world\\.h")
# ... and the experiments/ rules: it may not include app/, executor/ may not include it (and
# experiments/ including executor/ is no violation: exactly these two are reported).
add_test(NAME layering_experiments_rules
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layering/fixture_experiments
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering_experiments_rules PROPERTIES
  PASS_REGULAR_EXPRESSION "2 layering violation.*executor/bad\\.h:[0-9]+: executor/ must not include experiments/.*experiments/bad\\.cpp:[0-9]+: experiments/ must not include app/")

# Hostile inputs run through the real command line under ulimit -v and a timeout (issue 14).
include(${CMAKE_CURRENT_SOURCE_DIR}/data/hostile/hostile.cmake)

# `cohabit test` on the shipped scenarios and on one that fails (issue 15).
include(${CMAKE_CURRENT_SOURCE_DIR}/scenarios/cohabit_test.cmake)
# The player page (frames/index.html) in headless Chromium, driven by Node over the DevTools pipe
# (tests/app/player/); skipped, with a message, where Chromium or Node is missing.
add_test(NAME Player.ChromiumPlaysSeeksAndLogsNoErrors
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/app/player/run.sh $<TARGET_FILE:cohabit> ${PROJECT_SOURCE_DIR})
set_tests_properties(Player.ChromiumPlaysSeeksAndLogsNoErrors PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 150)
