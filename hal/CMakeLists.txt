# skate-hal: the hardware layer. skate::hal (driver plugin API, safety layer, UDP protocol,
# HAL config) links the SDK only; skate-hal adds the DDS transport; the UDP driver is a plugin
# loaded by the core PluginLoader; skate-robot-emulator is the Bullet robot of skate-sim
# (skate::sim_physics) behind the UDP protocol. Nothing here links estimator, planner or
# controller code.
find_package(CLI11 CONFIG REQUIRED)

add_library(skate_hal SHARED
  src/hal_config.cc
  src/hardware_driver.cc
  src/safety_layer.cc
  src/udp_protocol.cc
  src/udp_socket.cc
)
add_library(skate::hal ALIAS skate_hal)
set_target_properties(skate_hal PROPERTIES
  OUTPUT_NAME skate_hal
  EXPORT_NAME hal
  VERSION ${PROJECT_VERSION})
target_include_directories(skate_hal PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skate_hal PUBLIC skate::core PRIVATE tinyxml2::tinyxml2)
skate_set_warnings(skate_hal)
install(TARGETS skate_hal
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The UDP low-level driver plugin (class skate::hal::UdpDriver).
skate_add_plugin(skate_hal_udp drivers/udp/udp_driver.cc)
target_link_libraries(skate_hal_udp PRIVATE skate::hal)
install(TARGETS skate_hal_udp LIBRARY DESTINATION ${SKATE_PLUGIN_INSTALL_DIR})

add_executable(skate-hal app/hal_main.cc)
target_include_directories(skate-hal PRIVATE ${PROJECT_SOURCE_DIR}/core/host)  # loop_timing.h
target_link_libraries(skate-hal PRIVATE skate::hal skate::transport CLI11::CLI11)
add_dependencies(skate-hal skate_hal_udp)
skate_set_warnings(skate-hal)
install(TARGETS skate-hal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(skate-robot-emulator emulator/emulator_main.cc)
target_link_libraries(skate-robot-emulator PRIVATE skate::hal skate::sim_physics CLI11::CLI11)
skate_set_warnings(skate-robot-emulator)
install(TARGETS skate-robot-emulator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
