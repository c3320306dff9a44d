# The hostile inputs of issue 14 (tests/data/hostile/README.md), one CTest test per input class:
# each runs the real `cohabit` under `ulimit -v` (2 GiB) and a 60 s timeout through run_case.sh
# and checks its exact exit code and what it printed. The large inputs are written at test time
# by hostile_generate (the fixture `hostile.generate`) into build/tests/hostile/.
set(_hostile_src ${CMAKE_CURRENT_LIST_DIR})
set(_hostile_gen ${CMAKE_BINARY_DIR}/tests/hostile)

add_executable(hostile_generate ${_hostile_src}/generate.cpp)
target_link_libraries(hostile_generate PRIVATE cohabit_warnings)
add_test(NAME hostile.generate COMMAND hostile_generate ${PROJECT_SOURCE_DIR} ${_hostile_gen})
set_tests_properties(hostile.generate PROPERTIES FIXTURES_SETUP hostile_files TIMEOUT 120)

# cohabit_hostile(NAME EXIT STDERR_REGEX STDOUT_REGEX [GENERATED] [FOREIGN DIR] ARGS ...): the test
# hostile.NAME runs `cohabit ARGS` from the source folder (GENERATED: it reads the generated files).
function(cohabit_hostile name exit_code err_re out_re)
  cmake_parse_arguments(PARSE_ARGV 4 H "GENERATED" "FOREIGN" "")
  set(foreign)
  if(H_FOREIGN)
    set(foreign --foreign ${H_FOREIGN})
  endif()
  add_test(NAME hostile.${name}
    COMMAND bash ${_hostile_src}/run_case.sh ${exit_code} "${err_re}" "${out_re}" ${foreign} -- $<TARGET_FILE:cohabit>
            ${H_UNPARSED_ARGUMENTS}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(hostile.${name} PROPERTIES TIMEOUT 120 LABELS hostile)
  if(H_GENERATED)
    set_tests_properties(hostile.${name} PROPERTIES FIXTURES_REQUIRED hostile_files)
  endif()
endfunction()

set(H tests/data/hostile)
set(G ${_hostile_gen})
set(LOC "[0-9]+: error: ")  # the column, after a line the case names
set(LINECOL "[0-9]+:[0-9]+: error: ")

# --- Empty files --------------------------------------------------------------------------------
cohabit_hostile(empty-problem 2 "^${H}/empty.yaml:1:1: error: the file is empty" "" plan ${H}/empty.yaml)
cohabit_hostile(comment-only-problem 2 "^${H}/comment-only.yaml:1:1: error: the file is empty" "" check ${H}/comment-only.yaml)

cohabit_hostile(huge-file 2 "^${G}/huge-file.yaml:1:1: error: the file is larger than 16 MiB" "" GENERATED plan ${G}/huge-file.yaml)

# --- Formulas: depth, length, integers ----------------------------------------------------------
cohabit_hostile(deep-nesting 2 "^${G}/deep-nesting.yaml:2:${LOC}syntax error: formula nested deeper than 1000 levels" ""
  GENERATED plan ${G}/deep-nesting.yaml)
cohabit_hostile(flat-chain 0 "" "^value: 1.000000$" GENERATED plan ${G}/flat-chain.yaml)
cohabit_hostile(overflow-duration 2 "^${H}/overflow-duration.yaml:9:${LOC}integer overflow" "" plan ${H}/overflow-duration.yaml)
cohabit_hostile(overflow-goal 2 "^${H}/overflow-goal.yaml:14:${LOC}integer overflow" "" check ${H}/overflow-goal.yaml)
cohabit_hostile(overflow-range 2 "^${H}/overflow-range.yaml:16:${LOC}range .* is too large" "" check ${H}/overflow-range.yaml)

# --- Grounding: quantifiers, objects, instances, types -------------------------------------------
cohabit_hostile(unused-quantifiers-nested 0 "" "^value: 1.000000$" GENERATED plan ${G}/unused-quantifiers-nested.yaml)
cohabit_hostile(unused-quantifiers-flat 0 "" "^value: 1.000000$" GENERATED plan ${G}/unused-quantifiers-flat.yaml)
cohabit_hostile(quantifier-product 2 "^${G}/quantifier-product.yaml:2:${LOC}grounding takes more than 10000000 steps" ""
  GENERATED check ${G}/quantifier-product.yaml)
cohabit_hostile(int-domain 2 "^${H}/int-domain.yaml:14:${LOC}'v' ranges over 2000000001 values" "" check ${H}/int-domain.yaml)
cohabit_hostile(objects-100000 0 "" "^value: 1.000000$" GENERATED plan ${G}/objects-100000.yaml)
cohabit_hostile(slots-2param-100000 2 "^${G}/slots-2param-100000.yaml:8:${LOC}state variable 'near' has 10000000000 instances" ""
  GENERATED check ${G}/slots-2param-100000.yaml)
cohabit_hostile(action-3param-1000 2 "^${G}/action-3param-1000.yaml:10:${LOC}robot action 'move' has 1000000000 instances" ""
  GENERATED plan ${G}/action-3param-1000.yaml)
cohabit_hostile(action-2param-3000 3
  "^cohabit plan: budget ran out: the memory budget \\(256.0 MiB; --max-memory to raise it\\) while grounding robot action 'move' \\(${G}/action-2param-3000.yaml:10:"
  "" GENERATED plan ${G}/action-2param-3000.yaml --max-memory 256)
cohabit_hostile(types-10000 3
  "^cohabit check: budget ran out: the memory budget \\([0-9.]+ [MG]iB; --max-memory to raise it\\) while declaring type 't0'"
  "" GENERATED check ${G}/types-10000.yaml)

# --- Clocks: horizon and human time of 10^9 minutes -----------------------------------------------
cohabit_hostile(horizon-1e9 3 "^cohabit plan: budget ran out: the memory budget \\([0-9.]+ [MG]iB; --max-memory to raise it\\) while searching" "^status: budget$"
  plan ${H}/horizon-1e9.yaml)
cohabit_hostile(human-time-1e9 3 "^cohabit plan: budget ran out: the memory budget \\(64.0 MiB; --max-memory to raise it\\) while searching" "^status: budget$"
  plan ${H}/human-time-1e9.yaml --max-memory 64)
# The diagnosis after a time budget ran out gets what is left of it, at least a tenth (here 0.1 s):
# before, it re-expanded 20 000 beliefs for as long as that took.
cohabit_hostile(diagnosis-time 3 "^cohabit plan: budget ran out: the time budget \\(1 s; --max-seconds to raise it\\) while searching"
  "why: \\(the diagnosis stopped at its time limit of [0-9.e+-]+ s, having looked at [0-9]+ belief situations"
  plan ${H}/diagnosis-time.yaml --max-seconds 1)
# And what is left of the memory budget, at least a tenth (30 MiB): before, it grew past 2 GiB.
cohabit_hostile(diagnosis-memory 3 "^cohabit plan: budget ran out: the memory budget \\(300.0 MiB; --max-memory to raise it\\) while searching"
  "why: \\(the diagnosis stopped at its memory limit of 30.0 MiB, having looked at [0-9]+ belief situations"
  plan ${H}/diagnosis-memory.yaml --max-memory 300)
cohabit_hostile(small-memory-budget 3 "^cohabit plan: budget ran out: the memory budget \\(1.0 MiB; --max-memory to raise it\\) while searching" "^status: budget$"
  plan scenarios/peis-home/test-run-problem.yaml --max-memory 1)

# --- Homes and scenarios ------------------------------------------------------------------------
cohabit_hostile(home-huge-room 2 "^${H}/home-huge-room.yaml:3:29: error: 'rect' must be a number from -10000 to 10000, got 1e300" ""
  check ${H}/home-huge-room.yaml)
cohabit_hostile(home-many-vertices 2 "^${G}/home-many-vertices.yaml:3:14: error: 'polygon' has 100000 vertices; at most 256" ""
  GENERATED check ${G}/home-many-vertices.yaml)
cohabit_hostile(scenario-many-sensors 2 "^${G}/scenario-many-sensors.yaml:${LINECOL}.*more than 1000 sensors" ""
  GENERATED FOREIGN ${_hostile_gen}/out-sensors run ${G}/scenario-many-sensors.yaml --no-frames --out ${_hostile_gen}/out-sensors)
cohabit_hostile(scenario-huge-sigma 2 "^${H}/scenario-huge-sigma.yaml:${LINECOL}'sigma' must be a number greater than 0 and at most 10, got 1e300" ""
  run ${H}/scenario-huge-sigma.yaml --no-frames --out ${_hostile_gen}/out-sigma)
cohabit_hostile(scenario-huge-noise 2 "^${H}/scenario-huge-noise.yaml:${LINECOL}'noise' must be a number from 0 to 100, got 1e308" ""
  run ${H}/scenario-huge-noise.yaml --no-frames --out ${_hostile_gen}/out-noise)

# --- Command-line numbers -----------------------------------------------------------------------
set(AFTERNOON scenarios/three-rooms/afternoon.yaml)
cohabit_hostile(cli-until 2 "^--until: expected simulated time greater than 0 minutes and at most 10080 minutes \\(168h\\), as minutes \\(90\\) or with units \\(90m, 5h, 1h30m, 45s\\), got '2e14'" ""
  run ${AFTERNOON} --out ${_hostile_gen}/out-until --until 2e14)
cohabit_hostile(cli-seed 2 "^--seed: expected a seed: a whole number from 0 to 18446744073709551615 \\(decimal digits only\\), got '-1'" "" run ${AFTERNOON} --out ${_hostile_gen}/out-seed --seed -1)
cohabit_hostile(cli-sigma 2 "^--sigma: .*got 'nan'" "" run ${AFTERNOON} --out ${_hostile_gen}/out-nan --sigma nan)
cohabit_hostile(cli-sweep-noise 2 "^--noise: element 2 of '0,nan'" "" sweep ${AFTERNOON} --out ${_hostile_gen}/out-sweep --noise 0,nan)
cohabit_hostile(cli-max-memory 2 "^--max-memory: .*got '1e300'" "" plan scenarios/vacuum/example.yaml --max-memory 1e300)
cohabit_hostile(cli-max-seconds 2 "^--max-seconds: .*got 'nan'" "" plan scenarios/vacuum/example.yaml --max-seconds nan)
cohabit_hostile(cli-max-nodes 2 "^--max-nodes: .*got '-1'" "" plan scenarios/vacuum/example.yaml --max-nodes -1)

# --- Output folders -----------------------------------------------------------------------------
cohabit_hostile(foreign-output-folder 2 "--out .*holds other files and no .cohabit-output" ""
  FOREIGN ${_hostile_gen}/out-foreign run ${AFTERNOON} --no-frames --until 5 --out ${_hostile_gen}/out-foreign)
