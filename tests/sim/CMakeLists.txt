# The simulator's physics core: fast checks (unit) and multi-second runs (integration).
if(NOT TARGET skate::sim_physics)
  return()
endif()
find_package(octomap REQUIRED)

skate_add_test(sim_unit_test LABEL unit SOURCES sim_unit_test.cc LIBS skate::sim_physics)
add_dependencies(sim_unit_test skate_skates)

skate_add_test(sim_physics_test LABEL integration TIMEOUT 300
  SOURCES sim_physics_test.cc LIBS skate::sim_physics ${OCTOMAP_LIBRARIES})
target_include_directories(sim_physics_test SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
add_dependencies(sim_physics_test skate_skates)

skate_add_test(sim_allocation_test LABEL unit
  SOURCES sim_allocation_test.cc ../support/allocation_counter.cc LIBS skate::sim_physics)
add_dependencies(sim_allocation_test skate_skates)

skate_add_test(sim_friction_test LABEL unit SOURCES sim_friction_test.cc LIBS skate::sim_physics)
add_dependencies(sim_friction_test skate_skates)

skate_add_test(sensor_model_test LABEL unit SOURCES sensor_model_test.cc LIBS skate::sim_physics)

# Spawning from the lowest collider, on Bullet's own shapes.
skate_add_test(spawn_test LABEL unit SOURCES spawn_test.cc LIBS skate::sim_physics skate_robot_init)
add_dependencies(spawn_test skate_skates)

# The skate mount and the physical set-up check (skate/setup_check.h), with the skate plugins
# (this folder's helpers configure robots through them).
skate_add_test(setup_check_test LABEL unit SOURCES setup_check_test.cc LIBS skate::sim_physics)
add_dependencies(setup_check_test skate_skates)

# Adapting to a robot nobody tuned for: claw push starts, the planner's and controller's
# parameters for it, and `skate robot init` writing them.
skate_add_test(skating_adaptation_test LABEL unit SOURCES skating_adaptation_test.cc
               LIBS skate::sim_physics skate_robot_init)
add_dependencies(skating_adaptation_test skate_skates skate_estimators skate_planners
                 skate_controllers skate_ekf skate_skating_planner skate_vmc)

# The skating planner's brake, ticked on its own (stages, speeds, parking, release, no
# allocation) and its configuration.
skate_add_test(claw_brake_test LABEL unit
  SOURCES claw_brake_test.cc ../support/allocation_counter.cc LIBS skate::sim_physics)
add_dependencies(claw_brake_test skate_skates skate_estimators skate_planners skate_controllers
                 skate_ekf skate_skating_planner skate_vmc)
# The stepping turn's reach, as the robot config sets it (refused beyond the legs' reach).
skate_add_test(step_turn_config_test LABEL unit SOURCES step_turn_config_test.cc
  LIBS skate::sim_physics)
add_dependencies(step_turn_config_test skate_skates skate_estimators skate_planners
                 skate_controllers skate_ekf skate_skating_planner skate_vmc)

# The wheel lock alone (a reconfigurable skate): holds on the 10° incline, slips at its bound,
# engages and lets go in its declared time, only resists.
skate_add_test(wheel_lock_test LABEL integration TIMEOUT 120
  SOURCES wheel_lock_test.cc LIBS skate::sim_physics)
add_dependencies(wheel_lock_test skate_skates)
skate_add_test(locked_stance_test LABEL unit
  SOURCES locked_stance_test.cc ../support/allocation_counter.cc LIBS skate::sim_physics)
add_dependencies(locked_stance_test skate_skates skate_estimators skate_planners skate_controllers
                 skate_ekf skate_skating_planner skate_vmc)
