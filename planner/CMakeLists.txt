# Planner core: depends on no other project library.
file(GLOB COHABIT_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cohabit_add_library(cohabit_planner ALIAS cohabit::planner
  SOURCES ${COHABIT_PLANNER_SOURCES}
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE Boost::headers)  # Boost.Math: the normal quantile of discretised durations
