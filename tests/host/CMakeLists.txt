# skate-host with skate-sim over DDS (loopback profile, own domain).
add_test(NAME host.fault_containment
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fault_containment.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_plugins 140)
set_tests_properties(host.fault_containment PROPERTIES LABELS integration TIMEOUT 120)
# A simulator killed (SIGKILL, then restarted) or hung (SIGSTOP) mid-run: the host damps and
# reports the lost peer; stale Fast DDS shared memory is cleaned up. Domains 220-221.
foreach(case sim_kill sim_hang)
  if(case STREQUAL "sim_kill")
    set(domain 220)
  else()
    set(domain 221)
  endif()
  add_test(NAME host.peer_faults.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/peer_faults.sh ${PROJECT_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${domain} ${case})
  set_tests_properties(host.peer_faults.${case} PROPERTIES LABELS integration TIMEOUT 240)
endforeach()
