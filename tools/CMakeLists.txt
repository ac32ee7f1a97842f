find_package(CLI11 CONFIG REQUIRED)
add_subdirectory(view)  # skate view's library and the bundled replay page

# skate robot init's logic (tools/robot_init), a library of its own for its tests.
add_library(skate_robot_init STATIC robot_init/robot_init.cc)
target_link_libraries(skate_robot_init PUBLIC skate::core PRIVATE urdfdom::urdfdom_model)
skate_set_warnings(skate_robot_init)

add_executable(skate skate/main.cc skate/check_command.cc skate/child_process.cc skate/robot_command.cc
  skate/plugins_command.cc skate/run_command.cc skate/regress_command.cc
  skate/regress_report.cc skate/regress_index.cc skate/security_command.cc skate/job_pool.cc
  skate/sweep_spec.cc skate/sweep_variant.cc skate/sweep_command.cc skate/sweep_report.cc skate/sweep_index.cc skate/sweep_cluster.cc
  teleop/teleop_command.cc teleop/teleop_link.cc teleop/script_source.cc
  teleop/keyboard_source.cc teleop/terminal_raw_mode.cc teleop/joystick_mapping.cc
  teleop/joystick_source.cc teleop/status_line.cc skate/view_command.cc)
# skate::transport for `skate teleop` (DDS), skate::evaluation for `skate run`'s figures,
# skate::sim_physics for reading worlds (provenance, checks); never estimator, planner or
# controller code.
target_link_libraries(skate PRIVATE skate::runtime skate::evaluation skate::transport skate::hal
                      skate::sim_physics skate_robot_init skate_view tinyxml2::tinyxml2 CLI11::CLI11)
skate_set_warnings(skate)
install(TARGETS skate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The shipped OctoMap terrains, written at build time into <build>/data (never committed).
find_package(octomap REQUIRED)
add_executable(skate-terrain terrain/skate_terrain.cc)
target_link_libraries(skate-terrain PRIVATE ${OCTOMAP_LIBRARIES} CLI11::CLI11)
target_include_directories(skate-terrain SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
skate_set_warnings(skate-terrain)
set(SKATE_MAPPED_FLOOR ${PROJECT_BINARY_DIR}/data/mapped_floor.bt)
add_custom_command(OUTPUT ${SKATE_MAPPED_FLOOR}
  COMMAND skate-terrain ${SKATE_MAPPED_FLOOR} --x -2 12 --y -2 2 --resolution 0.1 --height 0
  DEPENDS skate-terrain COMMENT "OctoMap terrain mapped_floor.bt")
add_custom_target(skate_terrain_maps ALL DEPENDS ${SKATE_MAPPED_FLOOR})
install(TARGETS skate-terrain RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${SKATE_MAPPED_FLOOR} DESTINATION ${CMAKE_INSTALL_DATADIR}/skate/data)

