find_package(CLI11 CONFIG REQUIRED)

add_executable(skate skate/main.cc skate/check_command.cc skate/plugins_command.cc
  skate/run_command.cc skate/run_metrics.cc skate/csv_table.cc skate/regress_command.cc
  skate/regress_report.cc)
target_link_libraries(skate PRIVATE skate::core CLI11::CLI11)
skate_set_warnings(skate)
install(TARGETS skate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TARGET skate::sim_physics)
  add_executable(skate-inprocess inprocess/skate_inprocess.cc)
  target_link_libraries(skate-inprocess PRIVATE skate::core skate::sim_physics CLI11::CLI11)
  skate_set_warnings(skate-inprocess)
endif()
