# Scenario loader: the only target that links yaml-cpp (kept PRIVATE so YAML
# types never leak into other targets' headers).
file(GLOB COHABIT_LOADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/loader/*.cpp)
cohabit_add_library(cohabit_loader ALIAS cohabit::loader
  SOURCES ${COHABIT_LOADER_SOURCES}
  PUBLIC cohabit_planner cohabit_sim cohabit_executor
  PRIVATE yaml-cpp)

if(COHABIT_FUZZ)
  return()  # the fuzz harnesses need the loader only
endif()

# The command-line program, placed at build/cohabit.
file(GLOB COHABIT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(cohabit ${COHABIT_APP_SOURCES})
target_link_libraries(cohabit PRIVATE
  cohabit_warnings cohabit_loader cohabit_executor cohabit_experiments cohabit_render CLI11::CLI11 TBB::tbb)
set_target_properties(cohabit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
