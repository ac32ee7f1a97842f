# skate_add_plugin(NAME SOURCES...): a plugin library loadable by the Skate plugin loader.
# Installed with the SDK so out-of-tree projects build plugins the same way in-tree ones are.
function(skate_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE skate::core)
  set_target_properties(${name} PROPERTIES
    PREFIX "lib")
  if(DEFINED SKATE_PLUGIN_OUTPUT_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SKATE_PLUGIN_OUTPUT_DIR})
  endif()
  if(COMMAND skate_set_warnings)
    skate_set_warnings(${name})
  endif()
endfunction()
