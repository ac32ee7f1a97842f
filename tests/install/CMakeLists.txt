# The out-of-tree example examples/inline_skate, built against a relocated install of Skate.
# Each test installs to its own temporary prefix, so they may run in parallel.
add_test(NAME install.inline_skate_example
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/inline_skate_example.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} run)
# Install + build (~1 min on 2 cores) and a 20 s scenario in lockstep over DDS.
set_tests_properties(install.inline_skate_example PROPERTIES LABELS integration TIMEOUT 600)

add_test(NAME install.inline_skate_abi_mismatch
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/inline_skate_example.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} abi)
set_tests_properties(install.inline_skate_abi_mismatch PROPERTIES LABELS integration TIMEOUT 300)
