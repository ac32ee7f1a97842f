# skate-host with skate-sim over DDS (loopback profile, own domain).
skate_test_domains(domain 1)
add_test(NAME host.fault_containment
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fault_containment.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_plugins ${domain})
set_tests_properties(host.fault_containment PROPERTIES LABELS integration TIMEOUT 120)
# A simulator killed (SIGKILL, then restarted) or hung (SIGSTOP) mid-run: the host damps and
# reports the lost peer; stale Fast DDS shared memory is cleaned up.
foreach(case sim_kill sim_hang)
  skate_test_domains(domain 1)
  add_test(NAME host.peer_faults.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/peer_faults.sh ${PROJECT_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${domain} ${case})
  set_tests_properties(host.peer_faults.${case} PROPERTIES LABELS integration TIMEOUT 240)
endforeach()

# The lifecycle on every way out: the host deactivates its plugins, the HAL turns the motors off.
foreach(part host hal)
  skate_test_domains(domain 5)
  add_test(NAME host.lifecycle.${part}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lifecycle.sh ${PROJECT_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_plugins ${domain} ${part})
  set_tests_properties(host.lifecycle.${part} PROPERTIES LABELS integration TIMEOUT 300)
endforeach()

# The wheel lock through the whole stack: parked on the 10° incline in process, over DDS and
# through the HAL's UDP path (the same run bit for bit), and rolling away without the lock.
skate_test_domains(domain 2)
add_test(NAME host.park_on_incline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/park_on_incline.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/report/park_on_incline ${domain})
set_tests_properties(host.park_on_incline PROPERTIES LABELS integration TIMEOUT 240)
