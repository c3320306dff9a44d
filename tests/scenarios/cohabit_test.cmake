# The project's own scenario tests through `cohabit test` (issue 15): the shipped scenarios keep
# their expect: sections (exit 0, a JUnit suite each), and a scenario with an expectation the
# robot misses exits 5 naming the figure. check_cohabit_test.py runs the command and reads the
# XML with python3's xml.etree.
find_program(COHABIT_PYTHON3 python3 REQUIRED)
set(_ct ${CMAKE_CURRENT_LIST_DIR}/check_cohabit_test.py)

add_test(NAME scenarios.cohabit-test-shipped
  COMMAND ${COHABIT_PYTHON3} ${_ct} $<TARGET_FILE:cohabit> 0 ${CMAKE_BINARY_DIR}/tests/cohabit-test-shipped.xml
          --suite scenarios/peis-home/morning.yaml --suite scenarios/peis-home/morning-given-model.yaml
          --suite scenarios/peis-home/test-run.yaml
          --suite scenarios/three-rooms/afternoon.yaml --suite scenarios/three-rooms/afternoon-uncertain.yaml
          --suite scenarios/three-rooms/afternoon-robot-uncertain.yaml
          --suite scenarios/three-rooms/two-robots-run.yaml --suite scenarios/three-rooms/two-robots-recognized.yaml
          --line "^PASS scenarios/three-rooms/two-robots-run.yaml \\[agenda A1 seed 3\\] robot-cost 11.000 == 11$"
          --line "^PASS scenarios/peis-home/test-run.yaml \\[agenda A1 seed 1\\] branch-taken .*relax-complete.* == relax-complete$"
          --line "^cohabit test: [0-9]+ checks in 8 scenarios: [0-9]+ passed, 0 failed"
          -- scenarios/
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(scenarios.cohabit-test-shipped PROPERTIES LABELS scenarios TIMEOUT 600)

add_test(NAME scenarios.cohabit-test-failing
  COMMAND ${COHABIT_PYTHON3} ${_ct} $<TARGET_FILE:cohabit> 5 ${CMAKE_BINARY_DIR}/tests/cohabit-test-failing.xml
          --suite tests/data/expect/unaware-afternoon.yaml
          --line "^FAIL tests/data/expect/unaware-afternoon.yaml \\[agenda A1 seed 7 controller human-unaware\\] shared-room-minutes [0-9.]+ == 0  \\(expected at tests/data/expect/unaware-afternoon.yaml:[0-9]+:[0-9]+\\)$"
          --line "^PASS tests/data/expect/unaware-afternoon.yaml \\[agenda A1 seed 7\\] shared-room-minutes 0.000 == 0$"
          -- tests/data/expect/unaware-afternoon.yaml
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(scenarios.cohabit-test-failing PROPERTIES LABELS scenarios TIMEOUT 300)
