# skate::core — the SDK: plugin interfaces, loader, XML config, robot model, math.
# Depends on nothing else in the tree and not on DDS.
# 2: the second wave (SensorFrame without ground truth, StateEstimator v2; see docs/architecture.md).
set(SKATE_SDK_ABI_VERSION 2 CACHE INTERNAL "Binary compatibility version of plugins")
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/skate/version.h @ONLY)

add_library(skate_core SHARED
  src/config_error.cc
  src/dense_qp.cc
  src/link_collider.cc
  src/parameter_reader.cc
  src/plane_fit.cc
  src/plugin_loader.cc
  src/quintic_spline.cc
  src/robot_config.cc
  src/scenario_config.cc
  src/setup_check.cc
  src/robot_model.cc
  src/robot_model_urdf.cc
  src/robot_setup.cc
  src/types.cc
  src/xml_document.cc
)
add_library(skate::core ALIAS skate_core)
set_target_properties(skate_core PROPERTIES
  OUTPUT_NAME skate_core
  EXPORT_NAME core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${SKATE_SDK_ABI_VERSION})
target_include_directories(skate_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skate_core
  PUBLIC Eigen3::Eigen
  PRIVATE tinyxml2::tinyxml2 urdfdom::urdfdom_model ${CMAKE_DL_LIBS})
target_compile_features(skate_core PUBLIC cxx_std_20)
skate_set_warnings(skate_core)

install(TARGETS skate_core EXPORT SkateTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/skate DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/skate/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/skate)

# pkg-config for non-CMake users.
configure_file(cmake/skate.pc.in ${PROJECT_BINARY_DIR}/skate.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/skate.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
