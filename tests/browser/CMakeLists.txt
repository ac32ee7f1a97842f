# skate view's replay page in a real browser (Debian's headless Chromium driven by
# puppeteer-core from web/node_modules; docs/view.md). Label browser: scripts/test.sh runs it in
# the gcc tree only. Each test runs a 9 s scenario in process (a few seconds), writes its replay
# and checks it; about 15-25 s each.
set(browser_reports ${PROJECT_BINARY_DIR}/report/browser)
foreach(case "wheels_straight_short;wheels" "wheels_incline_10deg_short;ramp"
             "static_walk_short;point-feet")
  list(GET case 0 scenario)
  list(GET case 1 expect)
  add_test(NAME browser.replay.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.sh ${PROJECT_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/${scenario}.xml
                   ${expect} ${browser_reports}/${scenario})
  set_tests_properties(browser.replay.${scenario} PROPERTIES LABELS browser TIMEOUT 180)
endforeach()

# A robot drawn from meshes: its torso a COLLADA file, its shanks a binary STL.
add_test(NAME browser.replay.meshes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mesh_test.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${browser_reports}/meshes)
set_tests_properties(browser.replay.meshes PROPERTIES LABELS browser TIMEOUT 180)

add_test(NAME cli.view_bad_report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_report.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_BINARY_DIR}/report/view_bad_report)
set_tests_properties(cli.view_bad_report PROPERTIES LABELS unit TIMEOUT 60)

# The live view (skate view --live) in the browser while a real-time robot skates: real time,
# so alone on the machine (RUN_SERIAL); about 25 s.
# With --truth, the ground truth's torso pose and contact forces.
skate_test_domains(live_domain 2)
math(EXPR live_truth_domain "${live_domain} + 1")
add_test(NAME browser.live
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_test.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${browser_reports}/live ${live_domain} estimate)
add_test(NAME browser.live_truth
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_test.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${browser_reports}/live_truth ${live_truth_domain} truth)
set_tests_properties(browser.live browser.live_truth PROPERTIES LABELS browser TIMEOUT 150
                     RUN_SERIAL TRUE)
