# One Google Benchmark executable per bench/<name>.cpp -> bench_<name>.
file(GLOB COHABIT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS COHABIT_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE
    cohabit_warnings benchmark::benchmark cohabit_loader cohabit_planner cohabit_executor cohabit_render TBB::tbb)
  target_compile_definitions(bench_${name} PRIVATE COHABIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COHABIT_BINARY="$<TARGET_FILE:cohabit>")
  add_dependencies(bench_${name} cohabit)
endforeach()
