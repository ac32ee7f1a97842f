# Headless scenarios through skate-sim + skate-host over DDS (lockstep, EKF, seeded IMU noise).
# Each is `skate run`: it exits non-zero when a pass criterion of the scenario fails.
file(GLOB SKATE_SCENARIOS ${PROJECT_SOURCE_DIR}/configs/scenarios/*.xml)
foreach(scenario ${SKATE_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME regression.${name}
           COMMAND skate run ${scenario} --quiet --report ${PROJECT_BINARY_DIR}/report/${name})
  set_tests_properties(regression.${name} PROPERTIES LABELS regression TIMEOUT 600
                       RESOURCE_LOCK skate_regression_dds)
endforeach()

# The whole loop is deterministic: two runs with one seed, identical logs (timing aside).
add_test(NAME regression.determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR}/configs/scenarios/wheels_straight.xml
                 ${PROJECT_BINARY_DIR}/report/determinism)
set_tests_properties(regression.determinism PROPERTIES LABELS regression TIMEOUT 600
                     RESOURCE_LOCK skate_regression_dds)

# `skate regress`: every scenario, the Table I gaits five times each (seeds vary the IMU noise,
# trials 2..5 the ground friction by ±10 % and the initial heading by ±2°); --check asserts the COT bands
# and ratios of configs/reference/cot_bands.csv, every Table I cell filled with std > 0 and
# every figure a non-empty PNG (gnuplot). Serial: it already keeps two cores busy.
# gnuplot (gnuplot-nox, installed by scripts/install-deps.sh) draws the figures.
find_program(SKATE_GNUPLOT gnuplot REQUIRED)
# One run at a time here: since skate-host talks UDP only (a killed simulator's SHM made Fast
# DDS abort it), two lockstep runs side by side on 2 cores lose each other's 100 ms liveliness
# lease in about a third of the runs (measured: 16 of 22 first attempts, 3 of 5 trot trials).
# `skate regress` itself still defaults to two at a time, and reruns a lost run once.
add_test(NAME regression.regress
         COMMAND skate regress --configs ${PROJECT_SOURCE_DIR}/configs
                 --report ${PROJECT_BINARY_DIR}/report/regress --check --jobs 1)
set_tests_properties(regression.regress PROPERTIES LABELS regression TIMEOUT 900 RUN_SERIAL TRUE)
