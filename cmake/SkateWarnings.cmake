# skate_set_warnings(target): the project's warning set, -Werror when SKATE_WERROR is on.
function(skate_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(SKATE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
