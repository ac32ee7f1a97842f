# skate teleop and the host's operator input. DDS tests use the loopback profile and their own
# domains (skate_test_domains); the real-time ones run SERIAL (a loaded machine degrades a
# real-time robot).

# A ROS 2 publisher's stand-in: plain Fast DDS and the generated Twist type only.
add_executable(ros2_twist_publisher ros2_twist_publisher.cc)
target_link_libraries(ros2_twist_publisher PRIVATE skate::idl)
skate_set_warnings(ros2_twist_publisher)
set_target_properties(ros2_twist_publisher PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/tests)

# A ROS 2 subscriber's stand-in for the host's ROS 2 state topics: plain Fast DDS, generated types.
add_executable(ros2_state_subscriber ros2_state_subscriber.cc)
target_link_libraries(ros2_state_subscriber PRIVATE skate::idl)
skate_set_warnings(ros2_state_subscriber)
set_target_properties(ros2_state_subscriber PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/tests)

skate_add_test(operator_filter_test LABEL unit SOURCES operator_filter_test.cc LIBS skate::runtime)
skate_add_test(mode_arbiter_test LABEL unit SOURCES mode_arbiter_test.cc LIBS skate::runtime)

skate_add_test(teleop_input_test LABEL unit
  SOURCES teleop_input_test.cc
          ${PROJECT_SOURCE_DIR}/tools/teleop/keyboard_source.cc
          ${PROJECT_SOURCE_DIR}/tools/teleop/terminal_raw_mode.cc
          ${PROJECT_SOURCE_DIR}/tools/teleop/joystick_mapping.cc
          ${PROJECT_SOURCE_DIR}/tools/teleop/joystick_source.cc
          ${PROJECT_SOURCE_DIR}/tools/teleop/script_source.cc)
target_include_directories(teleop_input_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/teleop)

set(teleop_bin ${PROJECT_BINARY_DIR}/bin)
# The script's last argument is the test's DDS domain.
function(skate_teleop_test name label timeout serial)
  skate_test_domains(domain 1)
  add_test(NAME teleop.${name} COMMAND bash ${ARGN} ${domain})
  set_tests_properties(teleop.${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout}
                       RUN_SERIAL ${serial})
endfunction()

skate_teleop_test(script_drives_robot integration 150 TRUE
  ${CMAKE_CURRENT_SOURCE_DIR}/teleop_script_drive.sh ${teleop_bin} ${PROJECT_SOURCE_DIR})
skate_teleop_test(ros2_publisher_drives_host integration 120 TRUE
  ${CMAKE_CURRENT_SOURCE_DIR}/ros2_publisher_host.sh ${teleop_bin} ${PROJECT_SOURCE_DIR}
  $<TARGET_FILE:ros2_twist_publisher>)
skate_teleop_test(security integration 240 TRUE
  ${CMAKE_CURRENT_SOURCE_DIR}/teleop_security.sh ${teleop_bin} ${PROJECT_SOURCE_DIR})
skate_teleop_test(netns integration 150 TRUE
  ${CMAKE_CURRENT_SOURCE_DIR}/teleop_netns.sh ${teleop_bin} ${PROJECT_SOURCE_DIR})
skate_teleop_test(joystick_and_keyboard integration 60 FALSE
  ${CMAKE_CURRENT_SOURCE_DIR}/teleop_devices.sh ${teleop_bin} ${PROJECT_SOURCE_DIR})
skate_teleop_test(ros2_twist_only integration 240 TRUE
  ${CMAKE_CURRENT_SOURCE_DIR}/ros2_twist_only.sh ${teleop_bin} ${PROJECT_SOURCE_DIR}
  $<TARGET_FILE:ros2_twist_publisher>)
skate_teleop_test(ros2_state_topics integration 150 TRUE
  ${CMAKE_CURRENT_SOURCE_DIR}/ros2_state_topics.sh ${teleop_bin} ${PROJECT_SOURCE_DIR}
  $<TARGET_FILE:ros2_twist_publisher> $<TARGET_FILE:ros2_state_subscriber>)
skate_teleop_test(lan_insecure integration 120 FALSE
  ${CMAKE_CURRENT_SOURCE_DIR}/lan_insecure.sh ${teleop_bin} ${PROJECT_SOURCE_DIR})

# The ROS 2 IDL (idl/twist.idl, idl/ros2_msgs.idl) field by field against ROS 2 Humble's own
# message definitions, from npm's @foxglove/rosmsg-msgs-common (tests/ros2_msgdefs, installed by
# scripts/install-deps.sh): never against a copy written in the project.
add_test(NAME ros2.idl_matches_upstream
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_ros2_idl.py
                 ${PROJECT_SOURCE_DIR}/tests/ros2_msgdefs/node_modules/@foxglove/rosmsg-msgs-common/msgdefs/ros2humble
                 ${PROJECT_SOURCE_DIR}/idl/twist.idl ${PROJECT_SOURCE_DIR}/idl/ros2_msgs.idl)
set_tests_properties(ros2.idl_matches_upstream PROPERTIES LABELS unit)
