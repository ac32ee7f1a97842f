# skate-host with skate-sim over DDS (loopback profile, own domain).
add_test(NAME host.fault_containment
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fault_containment.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_plugins 140)
set_tests_properties(host.fault_containment PROPERTIES LABELS integration TIMEOUT 120)
