# skate-host: the SDK plus the DDS transport. Never links Bullet or a hardware driver.
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
add_executable(skate-host host_main.cc control_loop.cc host_log.cc operator_filter.cc)
target_link_libraries(skate-host PRIVATE skate::core skate::transport CLI11::CLI11 Threads::Threads)
skate_set_warnings(skate-host)
install(TARGETS skate-host RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
