skate_add_test(loader_test LABEL unit SOURCES loader_test.cc)
add_dependencies(loader_test skate_test_plugins skate_skates)
skate_add_test(config_test LABEL unit SOURCES config_test.cc)
add_dependencies(config_test skate_skates skate_estimators skate_planners skate_controllers)
skate_add_test(robot_model_test LABEL unit SOURCES robot_model_test.cc)
skate_add_test(math_test LABEL unit SOURCES math_test.cc)
skate_add_test(skate_model_test LABEL unit SOURCES skate_model_test.cc)
add_dependencies(skate_model_test skate_skates)
# ALGLIB (GPL) is a test-only oracle for the QP; it is never linked into anything installed.
skate_add_test(qp_test LABEL unit SOURCES qp_test.cc LIBS alglib)
target_include_directories(qp_test SYSTEM PRIVATE /usr/include/libalglib)
skate_add_test(no_allocation_test LABEL unit
               SOURCES no_allocation_test.cc ../support/allocation_counter.cc
               LIBS skate::runtime skate::runtime_dds skate::evaluation)
skate_test_domains(no_allocation_domain 1)  # the ROS 2 state tap's participant (loopback)
target_compile_definitions(no_allocation_test PRIVATE SKATE_TEST_DOMAIN=${no_allocation_domain})
add_dependencies(no_allocation_test skate_skates skate_estimators skate_planners skate_controllers
                 skate_ekf skate_skating_planner skate_vmc)
add_subdirectory(dds)
skate_add_test(scenario_criteria_test LABEL unit SOURCES scenario_criteria_test.cc
               LIBS skate::evaluation)
skate_add_test(step_turn_test LABEL unit SOURCES step_turn_test.cc)
skate_add_test(ekf_test LABEL unit SOURCES ekf_test.cc
               ${PROJECT_SOURCE_DIR}/plugins/estimators/ekf/leg_odometry_ekf.cc)
skate_add_test(ekf_consistency_test LABEL unit SOURCES ekf_consistency_test.cc
               ${PROJECT_SOURCE_DIR}/plugins/estimators/ekf/leg_odometry_ekf.cc)
find_package(Threads REQUIRED)
# Real time (a robot thread at 400 Hz, answer latency measured): integration and serial, and
# left to the gcc tree like the other real-time tests.
skate_add_test(loop_pacing_test LABEL integration SERIAL SOURCES loop_pacing_test.cc
               LIBS skate::runtime Threads::Threads)

# The replay page's mesh reader (tools/view).
skate_add_test(mesh_file_test LABEL unit SOURCES mesh_file_test.cc LIBS skate_view)
target_include_directories(mesh_file_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/view)
