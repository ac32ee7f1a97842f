# The `skate` front end as a user runs it.
file(GLOB SKATE_SHIPPED_ROBOT_CONFIGS ${PROJECT_SOURCE_DIR}/configs/robots/*.xml)
foreach(config ${SKATE_SHIPPED_ROBOT_CONFIGS})
  get_filename_component(name ${config} NAME_WE)
  add_test(NAME cli.check.${name} COMMAND skate check ${config})
  set_tests_properties(cli.check.${name} PROPERTIES LABELS unit TIMEOUT 60
                       PASS_REGULAR_EXPRESSION ": ok")
endforeach()

# Every other kind of shipped Skate XML: scenarios (robot, world, commands, criteria names),
# worlds and HAL configs.
file(GLOB SKATE_SHIPPED_XML ${PROJECT_SOURCE_DIR}/configs/scenarios/*.xml
     ${PROJECT_SOURCE_DIR}/configs/worlds/*.xml ${PROJECT_SOURCE_DIR}/configs/hal/*.xml)
foreach(file ${SKATE_SHIPPED_XML})
  get_filename_component(name ${file} NAME_WE)
  get_filename_component(folder ${file} DIRECTORY)
  get_filename_component(kind ${folder} NAME)
  add_test(NAME cli.check.${kind}.${name} COMMAND skate check ${file})
  set_tests_properties(cli.check.${kind}.${name} PROPERTIES LABELS unit TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "${name}.xml: ok")
endforeach()

# Broken physical set-ups: skate check names file, line, leg and number; skate-sim refuses.
skate_test_domains(broken_setup_domain 1)
add_test(NAME cli.check_broken_setup
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_broken_setup.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${broken_setup_domain})
set_tests_properties(cli.check_broken_setup PROPERTIES LABELS unit TIMEOUT 120)

add_test(NAME cli.plugins COMMAND skate plugins)
set_tests_properties(cli.plugins PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION "skate::WheelSkate +skate::SkateModel v3.*skate::PointFoot")

# A broken config: non-zero exit, and the message points at the file and line.
add_test(NAME cli.check_broken_config
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_broken_config.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR}/configs/robots/anymal_b_wheels.xml)
set_tests_properties(cli.check_broken_config PROPERTIES LABELS unit TIMEOUT 60)

# An incomplete report fails its evaluation, naming the file.
add_test(NAME cli.evaluate_missing_files
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/evaluate_missing_files.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.evaluate_missing_files PROPERTIES LABELS integration TIMEOUT 180)

# Broken Table I references (configs/reference): refused before any run, naming file and line.
add_test(NAME cli.regress_broken_reference
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regress_broken_reference.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.regress_broken_reference PROPERTIES LABELS unit TIMEOUT 60)
