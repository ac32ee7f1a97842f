find_package(benchmark REQUIRED)
# ALGLIB (GPL) is linked by this benchmark only, as the reference QP solver.
add_executable(skate-bench-control control_tick_bench.cc)
target_link_libraries(skate-bench-control PRIVATE skate::runtime_sim benchmark::benchmark alglib)
target_include_directories(skate-bench-control SYSTEM PRIVATE /usr/include/libalglib)
target_compile_definitions(skate-bench-control PRIVATE
  SKATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKATE_PLUGIN_BUILD_DIR="${SKATE_PLUGIN_OUTPUT_DIR}")
add_dependencies(skate-bench-control skate_skates skate_ekf skate_skating_planner skate_vmc)
skate_set_warnings(skate-bench-control)
