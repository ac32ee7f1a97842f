# Headless scenarios through skate-sim + skate-host over DDS (lockstep, EKF, seeded IMU noise).
# Each is `skate run`: it exits non-zero when a pass criterion of the scenario fails.
file(GLOB SKATE_SCENARIOS ${PROJECT_SOURCE_DIR}/configs/scenarios/*.xml)
foreach(scenario ${SKATE_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME regression.${name}
           COMMAND skate run ${scenario} --quiet --report ${PROJECT_BINARY_DIR}/report/${name})
  set_tests_properties(regression.${name} PROPERTIES LABELS regression TIMEOUT 600
                       RESOURCE_LOCK dds_regression_${name})
endforeach()

# The whole loop is deterministic: two runs with one seed, identical logs (timing aside).
add_test(NAME regression.determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR}/configs/scenarios/wheels_straight.xml
                 ${PROJECT_BINARY_DIR}/report/determinism)
set_tests_properties(regression.determinism PROPERTIES LABELS regression TIMEOUT 600)
