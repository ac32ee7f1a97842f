# Physics steps per second of the simulator core (Google Benchmark).
if(NOT TARGET skate::sim_physics)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(sim_step_bench sim_step_bench.cc)
target_link_libraries(sim_step_bench PRIVATE skate::sim_physics skate::core benchmark::benchmark)
target_compile_definitions(sim_step_bench PRIVATE
  SKATE_BINARY_DIR="${PROJECT_BINARY_DIR}"
  SKATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKATE_PLUGIN_BUILD_DIR="${SKATE_PLUGIN_OUTPUT_DIR}")
target_include_directories(sim_step_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
skate_set_warnings(sim_step_bench)
add_dependencies(sim_step_bench skate_skates)

# Physics alone on a skating run: a closed-loop run's commands replayed (physics_replay_bench.cc).
add_executable(skate-bench-physics physics_replay_bench.cc)
target_link_libraries(skate-bench-physics PRIVATE skate::runtime_sim)
target_compile_definitions(skate-bench-physics PRIVATE
  SKATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKATE_PLUGIN_BUILD_DIR="${SKATE_PLUGIN_OUTPUT_DIR}")
skate_set_warnings(skate-bench-physics)
add_dependencies(skate-bench-physics skate_skates skate_ekf skate_skating_planner skate_vmc)
