file(GLOB COHABIT_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cohabit_add_library(cohabit_sim ALIAS cohabit::sim
  SOURCES ${COHABIT_SIM_SOURCES}
  PUBLIC box2d::box2d)
