# The experiments: problem generation (`cohabit generate`), the paper's bench (`cohabit bench`) and
# the controller sweeps (`cohabit sweep`, `cohabit sweep-merge`).
# Above executor/, below app/: the YAML loader and the process runner are passed in as callbacks
# (experiments/hooks.h), so this target links neither yaml-cpp nor the app.
file(GLOB COHABIT_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cohabit_add_library(cohabit_experiments ALIAS cohabit::experiments
  SOURCES ${COHABIT_EXPERIMENTS_SOURCES}
  PUBLIC cohabit_planner cohabit_sim cohabit_recognition cohabit_executor
  PRIVATE Boost::headers nlohmann_json::nlohmann_json)
# Where default_domain_file() finds the shipped domains (scenarios/<domain>/domain.yaml).
target_compile_definitions(cohabit_experiments PRIVATE COHABIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
