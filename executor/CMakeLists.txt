file(GLOB COHABIT_EXECUTOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cohabit_add_library(cohabit_executor ALIAS cohabit::executor
  SOURCES ${COHABIT_EXECUTOR_SOURCES}
  PUBLIC cohabit_planner cohabit_sim cohabit_recognition
  PRIVATE nlohmann_json::nlohmann_json)
