# Headless scenarios through skate-sim + skate-host over DDS (lockstep, EKF, seeded IMU noise).
# Each is `skate run`: it exits non-zero when a pass criterion of the scenario fails.
file(GLOB SKATE_SCENARIOS ${PROJECT_SOURCE_DIR}/configs/scenarios/*.xml)
foreach(scenario ${SKATE_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME regression.${name}
           COMMAND skate run ${scenario} --quiet --report ${PROJECT_BINARY_DIR}/report/${name})
  # Side by side (ctest -j): each run leases its own DDS domain and outlasts a busy machine.
  set_tests_properties(regression.${name} PROPERTIES LABELS regression TIMEOUT 600)
endforeach()

# The whole loop is deterministic: two runs over DDS and one in process with one seed, identical
# logs (timing aside).
add_test(NAME regression.determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR}/configs/scenarios/wheels_straight.xml
                 ${PROJECT_BINARY_DIR}/report/determinism)
set_tests_properties(regression.determinism PROPERTIES LABELS regression TIMEOUT 600)

# Three lockstep runs side by side plus a busy loop on every core: all pass, logs identical to
# the run alone.
add_test(NAME regression.determinism_under_load
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism_under_load.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/report/determinism_under_load)
set_tests_properties(regression.determinism_under_load PROPERTIES LABELS regression TIMEOUT 900
                     RUN_SERIAL TRUE)

# `skate run` reports a killed skate-sim or skate-host within 200 ms, logs kept.
foreach(victim sim host)
  add_test(NAME regression.run_child_death.${victim}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_child_death.sh $<TARGET_FILE:skate>
                   ${PROJECT_SOURCE_DIR} ${victim})
  set_tests_properties(regression.run_child_death.${victim} PROPERTIES LABELS integration
                       TIMEOUT 120)
endforeach()

# `skate regress`: every scenario, the Table I gaits five times each (seeds vary the IMU noise,
# trials 2..5 the ground friction by ±10 % and the initial heading by ±2°); --check asserts every
# trial's criteria, the COT bands
# and ratios of configs/reference/cot_bands.csv, every Table I cell filled with std > 0 and
# every figure a non-empty PNG (gnuplot). Serial: it already keeps two cores busy.
# gnuplot (gnuplot-nox, installed by scripts/install-deps.sh) draws the figures.
find_program(SKATE_GNUPLOT gnuplot REQUIRED)
# With the default jobs (the machine's cores): lockstep runs use a lease that outlasts a
# descheduled peer, and no run is re-run (a lost run fails the check).
add_test(NAME regression.regress
         COMMAND skate regress --configs ${PROJECT_SOURCE_DIR}/configs
                 --report ${PROJECT_BINARY_DIR}/report/regress --check)
set_tests_properties(regression.regress PROPERTIES LABELS regression TIMEOUT 900 RUN_SERIAL TRUE)

# Friction in each contact's frame: the straight runs at headings 0/30/45/90° agree within 3 %
# and no worse than seeds 1-5 do (in process, two at a time).
foreach(scenario wheels_straight ice_straight)
  add_test(NAME regression.heading_invariance.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/heading_invariance.sh $<TARGET_FILE:skate>
                   ${PROJECT_SOURCE_DIR}/configs/scenarios/${scenario}.xml
                   ${PROJECT_BINARY_DIR}/report/heading_invariance/${scenario})
  set_tests_properties(regression.heading_invariance.${scenario} PROPERTIES LABELS regression
                       TIMEOUT 900 RUN_SERIAL TRUE)
endforeach()

# Numerical convergence: twice the physics rate, twice the solver iterations, within 5 %.
foreach(scenario wheels_straight trot)
  add_test(NAME regression.convergence.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/convergence.sh $<TARGET_FILE:skate>
                   ${PROJECT_SOURCE_DIR}/configs/scenarios/${scenario}.xml 1200 50
                   ${PROJECT_BINARY_DIR}/report/convergence/${scenario})
  set_tests_properties(regression.convergence.${scenario} PROPERTIES LABELS regression
                       TIMEOUT 900 RUN_SERIAL TRUE)
endforeach()

# The wheel scenarios without their wheel encoders, seeds 1-5: every criterion holds, the
# estimator's with the scenario's `without_wheel_encoders` bounds (in process, two at a time).
set(SKATE_ENCODER_SCENARIOS wheels_straight wheels_turn wheels_incline_10deg backward_skating
    anymal_c_wheels_straight wheels_octomap_floor)
list(TRANSFORM SKATE_ENCODER_SCENARIOS PREPEND ${PROJECT_SOURCE_DIR}/configs/scenarios/)
list(TRANSFORM SKATE_ENCODER_SCENARIOS APPEND .xml)
add_test(NAME regression.without_wheel_encoders
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/without_wheel_encoders.sh $<TARGET_FILE:skate>
                 ${PROJECT_BINARY_DIR}/report/without_wheel_encoders ${SKATE_ENCODER_SCENARIOS})
set_tests_properties(regression.without_wheel_encoders PROPERTIES LABELS regression TIMEOUT 900
                     RUN_SERIAL TRUE)

# A skate of two wheels side by side (a test plugin): the contact metrics hold for its geometry.
add_test(NAME regression.side_by_side_wheels
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/side_by_side_wheels.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(regression.side_by_side_wheels PROPERTIES LABELS regression TIMEOUT 300)

# Robots nobody tuned for (tests/support/quadruped_urdf.py --sample): `skate robot init` from the
# wheel template, then wheels_straight with only the robot config changed; every one passes.
add_test(NAME regression.generated_robots_wheels_straight
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generated_robots.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} wheels_straight anymal_b_wheels)
set_tests_properties(regression.generated_robots_wheels_straight PROPERTIES LABELS regression
                     TIMEOUT 600)

# Standing on a 3° slope: the claw brake stops the rolling-back robot and holds it parked.
add_test(NAME regression.stand_on_slope
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stand_on_slope.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/report/stand_on_slope)
set_tests_properties(regression.stand_on_slope PROPERTIES LABELS regression TIMEOUT 300)

# skate regress's index.html with a failed run (a copy of wheels_straight asked for 5 m/s).
add_test(NAME regression.regress_index
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regress_index.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/report/regress_index)
set_tests_properties(regression.regress_index PROPERTIES LABELS regression TIMEOUT 300)

# Walking on locked skates: the wheel robot with a lock, the trot planner with lock_wheels, the
# EKF taking a touchdown only once the foot has stopped; seeds 1-5 walk, by force alone it falls.
add_test(NAME regression.walk_on_locked_wheels
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/walk_on_locked_wheels.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/report/walk_on_locked_wheels)
set_tests_properties(regression.walk_on_locked_wheels PROPERTIES LABELS regression TIMEOUT 300)
