find_package(GTest REQUIRED)
include(GoogleTest)

# DDS domains of the tests, handed out here so that no two tests can share one (ctest runs them
# side by side): skate_test_domains(VAR COUNT) sets VAR to the first of COUNT fresh ids.
# Tests get 10..89, the benchmarks' scripts 90..99; `skate run` leases 100..232 at run time
# (runtime/include/skate/runtime/domain_allocator.h); 0 is a robot's own default.
set_property(GLOBAL PROPERTY SKATE_NEXT_TEST_DOMAIN 10)
function(skate_test_domains var count)
  get_property(next GLOBAL PROPERTY SKATE_NEXT_TEST_DOMAIN)
  math(EXPR last "${next} + ${count} - 1")
  if(last GREATER 89)
    message(FATAL_ERROR "the tests need more than the DDS domains 10..89 (tests/CMakeLists.txt)")
  endif()
  math(EXPR after "${last} + 1")
  set_property(GLOBAL PROPERTY SKATE_NEXT_TEST_DOMAIN ${after})
  set(${var} ${next} PARENT_SCOPE)
endfunction()

# skate_add_test(NAME LABEL <unit|integration|regression|fuzz> SOURCES ... [LIBS ...]
#                [TIMEOUT s] [SERIAL])
# SERIAL: run alone (tests that measure real-time behaviour are disturbed by parallel load).
function(skate_add_test name)
  cmake_parse_arguments(T "SERIAL" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE skate::core GTest::gmock GTest::gtest GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    SKATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SKATE_BINARY_DIR="${PROJECT_BINARY_DIR}"
    SKATE_PLUGIN_BUILD_DIR="${SKATE_PLUGIN_OUTPUT_DIR}"
    SKATE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/test_plugins")
  skate_set_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  set(serial FALSE)
  if(T_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT} RUN_SERIAL ${serial}
    DISCOVERY_TIMEOUT 30)
endfunction()

add_subdirectory(test_plugins)
add_subdirectory(unit)
add_subdirectory(evaluation)
add_subdirectory(integration)
add_subdirectory(sim)
add_subdirectory(hal)

# Every shipped XML validates against its schema (xmllint).
add_test(NAME schema.validate_configs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_configs.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(schema.validate_configs PROPERTIES LABELS unit TIMEOUT 60)

add_subdirectory(cli)
add_subdirectory(regression)
add_subdirectory(host)
add_subdirectory(teleop)
add_subdirectory(fuzz)
add_subdirectory(sweep)
add_subdirectory(browser)  # skate view's replay page in headless Chromium

# The installed SDK: relocatable, find_package(Skate) from an out-of-tree plugin project.
add_test(NAME install.out_of_tree_plugin
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_build_out_of_tree.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.out_of_tree_plugin PROPERTIES LABELS integration TIMEOUT 300)
# The example third-party plugin project (examples/inline_skate) against the installed SDK.
add_subdirectory(install)
