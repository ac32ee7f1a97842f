# `skate sweep` (docs/sweep.md, docs/cluster.md). The runs are in process (no DDS domains) and
# two at a time; label regression so that the sanitizer tree (unit, integration) does not
# repeat them.
foreach(mode maps shards dims payload)
  add_test(NAME regression.sweep_${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_local.sh $<TARGET_FILE:skate>
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/report/sweep_${mode} ${mode})
  set_tests_properties(regression.sweep_${mode} PROPERTIES LABELS regression TIMEOUT 400)
endforeach()
# The Kubernetes manifest, parsed (it cannot run here).
add_test(NAME unit.sweep_k8s_manifest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_local.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/report/sweep_k8s k8s)
set_tests_properties(unit.sweep_k8s_manifest PROPERTIES LABELS unit TIMEOUT 60)
# A real single-node Slurm started by the test (as root), the sweep as a job array plus its
# merge job; fails, saying why, when the daemons cannot start.
add_test(NAME cluster.slurm_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep.sh $<TARGET_FILE:skate>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/report/slurm_sweep)
set_tests_properties(cluster.slurm_sweep PROPERTIES LABELS cluster TIMEOUT 600 RUN_SERIAL TRUE)
