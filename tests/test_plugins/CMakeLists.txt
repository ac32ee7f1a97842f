# Plugin libraries made for the loader tests; kept out of the real plugin directory.
set(SKATE_TEST_PLUGIN_OUTPUT ${PROJECT_BINARY_DIR}/test_plugins)
function(skate_add_test_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE skate::core)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SKATE_TEST_PLUGIN_OUTPUT})
  skate_set_warnings(${name})
endfunction()

skate_add_test_plugin(skate_test_good good_plugin.cc)
skate_add_test_plugin(skate_test_no_entry no_entry_plugin.cc)
skate_add_test_plugin(skate_test_abi_mismatch good_plugin.cc)
target_compile_definitions(skate_test_abi_mismatch PRIVATE SKATE_SDK_ABI_VERSION_OVERRIDE=99)
# The same plugin as the first wave's SDK (ABI 1) built it: the current SDK must refuse it.
skate_add_test_plugin(skate_test_abi_previous good_plugin.cc)
target_compile_definitions(skate_test_abi_previous PRIVATE SKATE_SDK_ABI_VERSION_OVERRIDE=1)
skate_add_test_plugin(skate_test_failing failing_plugins.cc)
add_custom_target(skate_test_plugins DEPENDS skate_test_good skate_test_no_entry skate_test_abi_mismatch
                  skate_test_abi_previous skate_test_failing)

# A third-party-style skate with two coaxial wheels side by side (the metrics must hold for it).
skate_add_test_plugin(skate_test_side_by_side side_by_side_skate.cc)
add_dependencies(skate_test_plugins skate_test_side_by_side)
