# The runtime: the logic every Skate process runs its loop with. Dependencies point down only:
#   skate::runtime       the loop driver (lockstep / real time, timeouts, lost peers, the
#                        lifecycle), the control loop, operator filter, host logs, links'
#                        interface, exit codes, CLI pieces. SDK + evaluation; no DDS, no Bullet.
#   skate::runtime_dds   the DDS robot links, operator input and status (skate::transport).
#   skate::runtime_sim   the simulated robot (skate-sim, the emulator, in-process) and the
#                        in-process link (skate::sim_physics); never linked by skate-host.
#   skate::runtime_sim_dds  skate-sim's ground-truth topic.
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_library(skate_runtime SHARED
  src/cli.cc
  src/domain_allocator.cc
  src/control_loop.cc
  src/controller_node.cc
  src/controller_process.cc
  src/host_log.cc
  src/loop_driver.cc
  src/operator_filter.cc
  src/mode_arbiter.cc
  src/stop_signal.cc)
add_library(skate::runtime ALIAS skate_runtime)
set_target_properties(skate_runtime PROPERTIES OUTPUT_NAME skate_runtime VERSION ${PROJECT_VERSION})
target_include_directories(skate_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(skate_runtime PUBLIC skate::core skate::evaluation CLI11::CLI11
                      PRIVATE Threads::Threads)
skate_set_warnings(skate_runtime)
install(TARGETS skate_runtime LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_library(skate_runtime_dds STATIC dds/src/dds_links.cc dds/src/ros2_state_publisher.cc)
add_library(skate::runtime_dds ALIAS skate_runtime_dds)
target_include_directories(skate_runtime_dds PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/dds/include>)
target_link_libraries(skate_runtime_dds PUBLIC skate::runtime skate::transport)
skate_set_warnings(skate_runtime_dds)

add_library(skate_runtime_sim SHARED sim/src/simulated_robot.cc sim/src/in_process_link.cc)
add_library(skate::runtime_sim ALIAS skate_runtime_sim)
set_target_properties(skate_runtime_sim PROPERTIES OUTPUT_NAME skate_runtime_sim VERSION ${PROJECT_VERSION})
target_include_directories(skate_runtime_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sim/include>)
target_link_libraries(skate_runtime_sim PUBLIC skate::runtime skate::sim_physics)
skate_set_warnings(skate_runtime_sim)
install(TARGETS skate_runtime_sim LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_library(skate_runtime_sim_dds STATIC sim/src/dds_truth_publisher.cc)
add_library(skate::runtime_sim_dds ALIAS skate_runtime_sim_dds)
target_link_libraries(skate_runtime_sim_dds PUBLIC skate::runtime_sim skate::runtime_dds)
skate_set_warnings(skate_runtime_sim_dds)
