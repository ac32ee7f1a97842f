find_package(CLI11 CONFIG REQUIRED)

add_executable(skate skate/main.cc skate/check_command.cc skate/plugins_command.cc
  skate/run_command.cc skate/run_metrics.cc skate/csv_table.cc skate/regress_command.cc
  skate/regress_report.cc skate/security_command.cc
  teleop/teleop_command.cc teleop/teleop_link.cc teleop/script_source.cc
  teleop/keyboard_source.cc teleop/terminal_raw_mode.cc teleop/joystick_mapping.cc
  teleop/joystick_source.cc teleop/status_line.cc)
# skate::transport for `skate teleop` (DDS); the other subcommands need only the SDK.
target_link_libraries(skate PRIVATE skate::core skate::transport CLI11::CLI11)
skate_set_warnings(skate)
install(TARGETS skate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TARGET skate::sim_physics)
  add_executable(skate-inprocess inprocess/skate_inprocess.cc)
  target_link_libraries(skate-inprocess PRIVATE skate::core skate::sim_physics CLI11::CLI11)
  skate_set_warnings(skate-inprocess)
endif()
