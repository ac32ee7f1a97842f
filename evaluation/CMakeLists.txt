# skate::evaluation — what a run's records mean: the log schema (the columns every log writer
# emits and every reader finds), the summaries (typed, JSON), the metrics (one small function
# each), the pass criteria and the fall rules, and the provenance of a report. It depends on
# the SDK only (no DDS, no Bullet), so the simulator, the runtime, the HAL and the tools all
# use it.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenSSL REQUIRED)  # SHA-256 of the input files

set(SKATE_BUILD_INFO_CC ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc)
set(SKATE_BUILD_INFO_LIBRARIES
  "Bullet=${SKATE_BULLET_VERSION}" "Fast DDS=${fastrtps_VERSION}" "Fast CDR=${fastcdr_VERSION}"
  "Eigen=${Eigen3_VERSION}" "urdfdom=${urdfdom_VERSION}" "OctoMap=${octomap_VERSION}"
  "tinyxml2=${tinyxml2_VERSION}" "nlohmann_json=${nlohmann_json_VERSION}")
# Every build: the commit and the dirty flag (the file changes only when they do).
add_custom_target(skate_build_info
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SKATE_BUILD_INFO_CC} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          "-DLIBRARIES=${SKATE_BUILD_INFO_LIBRARIES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/SkateBuildInfo.cmake
  BYPRODUCTS ${SKATE_BUILD_INFO_CC}
  COMMENT "build info (git commit)" VERBATIM)

add_library(skate_evaluation SHARED
  src/criteria.cc
  src/json_file.cc
  src/log_schema.cc
  src/log_table.cc
  src/provenance.cc
  src/run_logs.cc
  src/summaries.cc
  src/metrics/fall.cc
  src/metrics/heading.cc
  src/metrics/metric_support.cc
  src/metrics/skating.cc
  src/metrics/stop.cc
  src/metrics/summary_figures.cc
  src/metrics/tracking.cc
  src/metrics/travel.cc
  src/metrics/walking.cc
  src/metrics/work_by_phase.cc
  ${SKATE_BUILD_INFO_CC})
add_dependencies(skate_evaluation skate_build_info)
add_library(skate::evaluation ALIAS skate_evaluation)
set_target_properties(skate_evaluation PROPERTIES
  OUTPUT_NAME skate_evaluation
  EXPORT_NAME evaluation
  VERSION ${PROJECT_VERSION})
target_include_directories(skate_evaluation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# nlohmann_json is public: json_file.h is the one JSON interface of the project.
target_link_libraries(skate_evaluation
  PUBLIC skate::core nlohmann_json::nlohmann_json
  PRIVATE OpenSSL::Crypto)
skate_set_warnings(skate_evaluation)
install(TARGETS skate_evaluation
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
